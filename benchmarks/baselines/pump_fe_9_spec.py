"""Constants of the "pump-fe-9" benchmark (shared/BENCHMARKS.md), in SI units.

pump-fe-9 is the filling and emptying of a 9-piston axial pump at a fixed
swash angle. It has 11 states, in this order:

    y[0:9]  chamber pressures p_0 .. p_8 [Pa]
    y[9]    delivery volume pressure p1 [Pa]
    y[10]   hose volume pressure p2 [Pa]

Both hand-written baselines (pump_fe_9_numpy.py and pump_fe_9_casadi.py)
import their constants from here, so that they cannot drift apart. The
model equations themselves are written out (once per baseline) in those
two files; the spec text is repeated in each file's docstring.
"""

from __future__ import annotations

import math

# --- oil: rho(p) = RHO_REF * exp((p - P_REF) / BULK_MODULUS) -----------------
RHO_REF = 860.0  # kg/m3, density at P_REF
P_REF = 1.0e5  # Pa
BULK_MODULUS = 1.6e9  # Pa (B)

# --- orifice: mdot = CD * A * sqrt(2 rho((pa+pb)/2)) * rr(pa - pb) ----------
CD = 0.7  # discharge coefficient
DP_TRANSITION = 1.0e4  # Pa, dp_tr of rr(dp) = dp / (dp^2 + dp_tr^2)^(1/4)

# --- kinematics --------------------------------------------------------------
N_PISTONS = 9
SHAFT_SPEED_RPM = 1500.0
OMEGA = 2.0 * math.pi * SHAFT_SPEED_RPM / 60.0  # rad/s
PISTON_DIAMETER = 0.020  # m (d)
PITCH_RADIUS = 0.042  # m (R)
SWASH_ANGLE = math.radians(12.7)  # rad (alpha)
PISTON_AREA = math.pi * PISTON_DIAMETER**2 / 4.0  # m2 (A_p)
# V_i = DEAD_VOLUME + VOLUME_AMPLITUDE * (1 - cos theta_i)
VOLUME_AMPLITUDE = PISTON_AREA * PITCH_RADIUS * math.tan(SWASH_ANGLE)  # m3 (K_V)
DEAD_VOLUME = 1.5e-5  # m3 (V_dead)
# theta_i = OMEGA t + PISTON_PHASES[i]
PISTON_PHASES = tuple(2.0 * math.pi * i / N_PISTONS for i in range(N_PISTONS))

# --- port plate -------------------------------------------------------------
# A_s(th) = PORT_AREA_MAX * clip(min(th - dth, pi - dth - th) / ramp, 0, 1)
# A_d(th) = A_s((th - pi) mod 2 pi),  th = theta mod 2 pi
PORT_AREA_MAX = 2.0e-4  # m2 (A_max)
PORT_DEAD_ANGLE = math.radians(8.0)  # rad (dth)
PORT_RAMP_ANGLE = math.radians(10.0)  # rad (ramp)
SUCTION_PRESSURE = 1.0e5  # Pa

# --- delivery volume (p1) and hose (p2) ---------------------------------------
DELIVERY_VOLUME = 2.0e-4  # m3 (V1M)
DELIVERY_TO_HOSE_AREA = 5.0e-5  # m2 (A_12)
HOSE_VOLUME = 5.0e-4  # m3 (V2M)
LOAD_AREA = 1.049e-5  # m2 (A_load), hose to tank
TANK_PRESSURE = 1.0e5  # Pa

# --- run ----------------------------------------------------------------------
N_STATES = N_PISTONS + 2
IDX_P1 = N_PISTONS
IDX_P2 = N_PISTONS + 1
CHAMBER_START_PRESSURE = 1.0e5  # Pa
P1_START_PRESSURE = 150.0e5  # Pa
P2_START_PRESSURE = 150.0e5  # Pa
T_END = 0.2  # s (5 revolutions)
RTOL = 1.0e-6
ATOL = 1.0  # Pa, on every state

REVOLUTION_PERIOD = 2.0 * math.pi / OMEGA  # s, 0.04 s
EXPECTED_RIPPLE_FREQUENCY = N_PISTONS * SHAFT_SPEED_RPM / 60.0  # Hz, 225 Hz


def start_state() -> list[float]:
    """Start values [p_0..p_8, p1, p2] in Pa."""
    return [CHAMBER_START_PRESSURE] * N_PISTONS + [P1_START_PRESSURE, P2_START_PRESSURE]
