"""A flow source fills a volume that bleeds through a laminar orifice.

With the exponential-density liquid, dp/drho = B/rho, the flow source delivers
rho(p) Q and the orifice passes rho(max(p, p_tank)) G (p - p_tank) = rho(p) G
(p - p_tank) while p > p_tank, so the mass balance of the volume is exactly

    dp/dt = (B / rho) (rho Q - rho G (p - p_tank)) / V = B (Q - G (p - p_tank)) / V,

a linear ODE: p(t) = p_ss - (p_ss - p0) exp(-t / tau), p_ss = p_tank + Q/G,
tau = V / (B G). The plugged branch carries no flow.
"""
import numpy as np

import hydronet

Q = 30e-3 / 60          # 30 L/min
G = 1e-11
V = 2e-3
B = 1.6e9
P_TANK = 1e5
P0 = 1e5


def test_volume_fills_exponentially_to_the_relief_pressure():
    result = hydronet.load("circuits/examples/filling_with_relief.yaml").compile().simulate()
    p_ss, tau = P_TANK + Q / G, V / (B * G)
    exact = p_ss - (p_ss - P0) * np.exp(-result.t / tau)
    error = np.max(np.abs(result["volume.p"] - exact)) / p_ss
    assert error < 1e-6, f"max error {error:.2e} of the steady pressure (rtol 1e-9 run)"
    # the node name addresses the same pressure; the dead end carries no flow
    np.testing.assert_array_equal(result["supply.p"], result["volume.p"])
    assert np.max(np.abs(result["cap.port.m_flow"])) == 0.0
    np.testing.assert_allclose(result["dead_end.p"], result["volume.p"], rtol=1e-9)


def test_parameter_change_needs_no_recompilation():
    compiled = hydronet.load("circuits/examples/filling_with_relief.yaml").compile()
    source = compiled.source
    result = compiled.simulate(t_end=2.0, params={"relief.G": "2e-11 m^3/(s*Pa)"})
    assert compiled.source == source
    p_ss = P_TANK + Q / 2e-11
    tau = V / (B * 2e-11)
    exact = p_ss - (p_ss - P0) * np.exp(-2.0 / tau)
    assert abs(result["volume.p"][-1] - exact) / p_ss < 1e-6
