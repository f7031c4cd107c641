"""Hand-written baselines that hydronet's benchmarks are compared against.

pump_fe_9_spec    constants of the pump-fe-9 benchmark (shared/BENCHMARKS.md)
pump_fe_9_numpy   numpy RHS + analytic Jacobian, scipy solve_ivp BDF
pump_fe_9_casadi  CasADi SX model, CVODES BDF, gcc jit (needs casadi)
check_pump_fe_9   script: runs both, prints medians and their agreement
"""
