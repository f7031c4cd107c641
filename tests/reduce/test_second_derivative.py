"""der(der(x)) of a flange: a part reads the acceleration of the body it is
attached to. A rigid load J2 fixed to a rotor J on a torsion spring c must
ring at sqrt(c / (J + J2)). The torque acting on the load is J2 der(der(phi))
(sign rule: flange.tau acts on the part); the reduction turns it into a linear algebraic loop with the rotor's equation of
motion and solves it exactly."""
import math

import numpy as np
import pytest

import hydronet
from hydronet.errors import StructureError

LOAD = """schema_version: 1
component: RigidLoad
doc: An inertia that has no state of its own and reads the acceleration of its flange.
ports:
  flange: {domain: rotational, doc: the flange it is fixed to}
parameters:
  J2: {unit: kg*m^2, doc: its inertia}
equations:
  - {name: inertial_torque, eq: "flange.tau == J2 * der(der(flange.phi))"}
"""

CIRCUIT = """schema_version: 1
circuit: rotor_with_rigid_load
components:
  housing: {type: mechanical/rotational/Fixed}
  spring:  {type: mechanical/rotational/Spring, c: 1000 N*m/rad}
  rotor:   {type: mechanical/rotational/Inertia, J: 0.01 kg*m^2, phi0: 0.01 rad, w0: 0 rad/s}
  load:    {type: RigidLoad, J2: 0.03 kg*m^2}
nodes:
  mount: [housing.flange, spring.flange_a]
  shaft: [spring.flange_b, rotor.flange_a]
  end:   [rotor.flange_b, load.flange]
simulation: {t_end: 0.2 s, rtol: 1e-10, atol: 1e-12}
"""


def test_a_rigid_load_adds_its_inertia(tmp_path):
    (tmp_path / "RigidLoad.yaml").write_text(LOAD)
    (tmp_path / "circuit.yaml").write_text(CIRCUIT)
    compiled = hydronet.load(tmp_path / "circuit.yaml").compile()
    assert len(compiled.state_names) == 2  # the rotor's phi and w only
    result = compiled.simulate()
    omega = math.sqrt(1000 / (0.01 + 0.03))   # 158.11 rad/s, not sqrt(c/J) = 316.2
    exact = 0.01 * np.cos(omega * result.t)
    assert np.max(np.abs(result["rotor.phi"] - exact)) < 1e-6 * 0.01  # 5 periods at rtol 1e-10
    # the torque on the load is J2 times the rotor's angular acceleration
    np.testing.assert_allclose(result["load.flange.tau"], 0.03 * result["der(rotor.w)"],
                               rtol=1e-9, atol=1e-12)


def test_a_flange_without_a_velocity_state_is_refused(tmp_path):
    (tmp_path / "RigidLoad.yaml").write_text(LOAD)
    text = CIRCUIT.replace("rotor:   {type: mechanical/rotational/Inertia, J: 0.01 kg*m^2, "
                           "phi0: 0.01 rad, w0: 0 rad/s}",
                           "rotor:   {type: mechanical/rotational/Free}")
    text = text.replace("shaft: [spring.flange_b, rotor.flange_a]",
                        "shaft: [spring.flange_b, rotor.flange, load.flange]")
    text = text.replace("  end:   [rotor.flange_b, load.flange]\n", "")
    (tmp_path / "circuit.yaml").write_text(text)
    with pytest.raises(StructureError, match=r"der\(der\(load.flange.phi\)\) needs"):
        hydronet.load(tmp_path / "circuit.yaml").compile()


TIMER = """schema_version: 1
component: Timer
doc: A clock, so that the circuit has a state to integrate.
variables:
  clock: {unit: s, start: 0, doc: elapsed time}
equations:
  - {name: ticks, eq: "der(clock) == 1"}
"""

HELD = """schema_version: 1
circuit: held_load
components:
  drive:   {type: control/Sine, amplitude: 0.1, frequency: 50 Hz}
  motor:   {type: mechanical/rotational/PrescribedAngle}
  load:    {type: RigidLoad, J2: 0.03 kg*m^2}
  housing: {type: mechanical/rotational/Fixed, phi0: 0.2 rad}
  still:   {type: RigidLoad, J2: 0.05 kg*m^2}
  timer:   {type: Timer}
nodes:
  angle:  [drive.output, motor.angle]
  shaft:  [motor.flange, load.flange]
  mount:  [housing.flange, still.flange]
simulation: {t_end: 0.05 s, rtol: 1e-10, atol: 1e-12, max_step: 0.1 ms}
"""


def test_a_prescribed_or_held_flange_gives_its_own_acceleration(tmp_path):
    # On a prescribed angle 0.1 sin(2 pi 50 t) the load needs the torque
    # J2 * d2/dt2 = -J2 0.1 (2 pi 50)^2 sin(2 pi 50 t); on a held flange none.
    (tmp_path / "RigidLoad.yaml").write_text(LOAD)
    (tmp_path / "Timer.yaml").write_text(TIMER)
    (tmp_path / "held.yaml").write_text(HELD)
    result = hydronet.load(tmp_path / "held.yaml").compile().simulate()
    omega = 2 * math.pi * 50
    expected = -0.03 * 0.1 * omega**2 * np.sin(omega * result.t)
    np.testing.assert_allclose(result["load.flange.tau"], expected, rtol=1e-9, atol=1e-9)
    assert np.all(result["still.flange.tau"] == 0.0)


def test_chain_rule_through_mod_inside_abs_gives_a_plain_derivative():
    # sympy leaves Subs(Derivative(Mod(xi, 2 pi), xi), xi, 3x + 1) for d/dx of
    # abs(mod(3x + 1, 2 pi) - pi); d mod(u, c)/du = 1 almost everywhere
    import sympy

    from hydronet.reduce.derivatives import differentiate
    x = sympy.Symbol("x", real=True)
    result = differentiate(sympy.Abs(sympy.Mod(3 * x + 1, 2 * sympy.pi) - sympy.pi), x)
    assert not result.atoms(sympy.Subs, sympy.Derivative)
    assert result.subs(x, 0.2) == 3 * sympy.sign(sympy.Mod(1.6, 2 * sympy.pi) - sympy.pi)
