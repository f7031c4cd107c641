"""The report's PNG figures (hydronet.plots) and the report's output folder.

The cases are synthetic Results whose signals are closed-form functions of
the shaft angle theta = omega t (so every plotted value is known), written as
the seed circuits name them. The fluid is the library's fluids/MixtureOil,
whose density and bulk modulus are written out below from seed Eq. 2
(PUMP_MODEL.md section 1) as the independent reference.
"""
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from hydronet.cli import main
from hydronet.plots import PlotCase, density, fluid_curves, signal_names, write_figures
from hydronet.report import Case, Report, _kept_result, default_output_folder, run_report
from hydronet.results import Result

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
BAR = 1e5
# MixtureOil defaults (PUMP_MODEL.md section 11.1)
RHO_L0, P_0, B_0, R_G, T_G = 860.0, 1e5, 1.6e9, 287.0, 320.0
GAS = 2e-5   # the test circuit's gas mass fraction (not the default 1e-5)
FLUID = {"fluid.liquid_density": RHO_L0, "fluid.reference_pressure": P_0,
         "fluid.liquid_bulk_modulus": B_0, "fluid.gas_mass_fraction": GAS,
         "fluid.gas_constant": R_G, "fluid.gas_temperature": T_G, "fluid.pressure_floor": 2e3}


def mixture_density(p, y=GAS):
    """Seed Eq. 2: 1 / v, v = R_G T_G y / p + (1 - y) / (rho_L0 [1 + (p - p_0)/B_0])."""
    return 1 / (R_G * T_G * y / p + (1 - y) / (RHO_L0 * (1 + (p - P_0) / B_0)))


def mixture_bulk_modulus(p, y=GAS):
    """B = -v / (dv/dp), dv/dp differentiated by hand from Eq. 2."""
    v = 1 / mixture_density(p, y)
    dv_dp = -R_G * T_G * y / p**2 - (1 - y) / (RHO_L0 * B_0 * (1 + (p - P_0) / B_0) ** 2)
    return -v / dv_dp


@pytest.fixture(scope="module")
def circuit(tmp_path_factory):
    """A circuit file whose fluid entry modifies MixtureOil (only its fluid is read)."""
    path = tmp_path_factory.mktemp("plots") / "bench.yaml"
    path.write_text("schema_version: 1\ncircuit: bench\n"
                    f"fluid: {{type: fluids/MixtureOil, gas_mass_fraction: {GAS}}}\n"
                    "components:\n  tank: {type: hydraulic/Tank, p: 1 bar}\n"
                    "simulation: {t_end: 1e-3 s}\n")
    return path


def pressure_of(theta, ripple_bar):
    """p_d [Pa] = 150 bar + ripple sin(9 theta) + ripple/2 sin(18 theta)."""
    return (150 + ripple_bar * np.sin(9 * theta) + ripple_bar / 2 * np.sin(18 * theta)) * BAR


def synthetic(name, circuit, rpm=1500.0, revolutions=3, ripple_bar=2.0, swash_deg=0.05,
              step=False):
    speed = 2 * math.pi * rpm / 60
    t = np.arange(0, revolutions * 2 * math.pi / speed + 1e-12, 1e-5)
    theta = speed * t
    pressure = pressure_of(theta, ripple_bar)
    swash = np.radians(12.7 + swash_deg * np.sin(9 * theta + 0.3))
    if step:   # a step test: 6.4 deg -> 12.7 deg with a 10 ms lag at t = 20 ms
        swash = np.radians(np.where(t < 0.02, 6.4, 12.7 - 6.3 * np.exp(-(t - 0.02) / 0.01)))
    mass_flow = 1.2 + 0.05 * np.sin(9 * theta)
    names = ("delivery.p", "swash_plate.phi", "pump.delivery_passage.m_flow",
             "pump.delivery_cavity.p")
    columns = [pressure, swash, mass_flow, pressure]
    if step:   # the load-valve opening of S1: 5.22 -> 10.9 mm^2 at t = 20 ms
        names += ("load_opening",)
        columns.append(np.where(t < 0.02, 5.22e-6, 10.9e-6))
    result = Result(t=t, states=np.empty((t.size, 0)), outputs=np.column_stack(columns),
                    state_names=(), output_names=names, aliases={}, node_aliases={},
                    parameters=dict(FLUID))
    return PlotCase(name, result, speed, 9, 2, circuit)


def files(folder):
    return {path.name: path.read_bytes() for path in sorted(Path(folder).glob("*.png"))}


def test_every_figure_is_a_png_when_every_case_is_present(circuit, tmp_path):
    cases = [synthetic("V1", circuit), synthetic("V2", circuit, rpm=2000),
             synthetic("S1", circuit, step=True), synthetic("S2", circuit, step=True),
             synthetic("A1_real", circuit, ripple_bar=1.0, swash_deg=0.5)]
    figures = write_figures(cases, tmp_path)
    assert figures.skipped == []
    assert sorted(p.name for p in figures.written) == [
        "fig01_fluid.png", "fig08_delivery_pressure.png", "fig09_step_response.png",
        "fig11-20_A1_real.png", "fig14-18_swash_oscillation.png"]
    for name, content in files(tmp_path).items():
        assert content.startswith(PNG_SIGNATURE), name
        assert len(content) > 20_000, name   # drawn axes and curves, not an empty canvas


def test_figures_whose_cases_are_missing_are_skipped_with_a_note(circuit, tmp_path):
    figures = write_figures([synthetic("V1", circuit)], tmp_path)
    assert sorted(files(tmp_path)) == ["fig01_fluid.png", "fig08_delivery_pressure.png"]
    notes = "\n".join(figures.skipped)
    assert "fig09_step_response.png: skipped, no step-test case (S1, S2)" in notes
    assert "no active-control case" in notes and len(figures.skipped) == 3
    # an active-control case without its reference V1, and a record shorter than a revolution
    figures = write_figures([synthetic("A1", circuit), synthetic("V2", circuit, revolutions=0.5)],
                            tmp_path / "other")
    notes = "\n".join(figures.skipped)
    assert "case A1 has no uncontrolled reference case V1" in notes
    assert "fig08_delivery_pressure.png: skipped" in notes and "revolutions" in notes


def test_the_same_data_gives_the_same_bytes(circuit, tmp_path):
    cases = [synthetic("V1", circuit), synthetic("A1", circuit, ripple_bar=1.0)]
    write_figures(cases, tmp_path / "first")
    write_figures(cases, tmp_path / "second")
    first, second = files(tmp_path / "first"), files(tmp_path / "second")
    assert len(first) == 4 and first == second


def test_fig1_is_the_circuits_fluid_function(circuit, tmp_path):
    data = write_figures([synthetic("V1", circuit)], tmp_path).data["fig01_fluid.png"]
    own = data[f"y = {GAS:g} (case V1)"]
    # every plotted sample is seed Eq. 2 at its pressure (float rounding only: 1e-9)
    assert own["rho"] == pytest.approx(mixture_density(own["p"]), rel=1e-9)
    assert own["bulk_modulus"] == pytest.approx(mixture_bulk_modulus(own["p"]), rel=1e-7)
    for bar in (1.0, 200.0):
        # read off the curve by linear interpolation in log p (step 0.45 %); bound of the
        # error: (dp)^2/8 |rho''| < 1e-4 kg/m^3 at 1 bar, where rho'' is largest of the two
        p = bar * BAR
        on_curve = np.interp(np.log(p), np.log(own["p"]), own["rho"])
        assert abs(on_curve - mixture_density(p)) < 1e-4
        assert density(circuit, FLUID, np.array([p]))[0] == pytest.approx(on_curve, rel=1e-12)
    # the gas-free member of the family is the linear liquid rho_L0 [1 + (p - p_0)/B_0]
    liquid = data["y = 0"]
    assert liquid["rho"] == pytest.approx(RHO_L0 * (1 + (liquid["p"] - P_0) / B_0), rel=1e-12)
    # without parameters, the circuit's own modification (y = 2e-5) is used
    assert fluid_curves(circuit)["rho"] == pytest.approx(own["rho"], rel=1e-12)


def test_one_revolution_traces_span_360_degrees_at_the_shaft_angle(circuit, tmp_path):
    # V2's record ends at 3.3 revolutions: its last revolution starts at theta = 0.3 rev
    cases = [synthetic("V1", circuit), synthetic("V2", circuit, rpm=2000, revolutions=3.3)]
    data = write_figures(cases, tmp_path).data["fig08_delivery_pressure.png"]
    for name in ("V1", "V2"):
        angle, pressure = data[name]
        # 1024 uniform samples of the shaft angle in [0, 360): the span is 360 deg less a step
        assert len(angle) == 1024 and 0 <= angle[0] < 360 / 1024 and angle[-1] < 360
        assert np.diff(angle) == pytest.approx(np.full(1023, 360 / 1024), abs=1e-9)
        # the trace is p_d(theta) at its angle: linear resampling of 1e-5 s data errs by
        # A (9 omega dt)^2 / 8 < 1e-4 bar here; 1e-3 bar allowed
        expected = pressure_of(np.radians(angle), 2.0) / BAR
        assert np.max(np.abs(pressure - expected)) < 1e-3


def test_active_control_figure_data(circuit, tmp_path):
    cases = [synthetic("V1", circuit), synthetic("A1_stiff", circuit, ripple_bar=1.0,
                                                    swash_deg=0.5)]
    data = write_figures(cases, tmp_path).data["fig11-20_A1_stiff.png"]
    for name, ripple_bar in (("V1", 2.0), ("A1_stiff", 1.0)):
        orders, amplitude = data[f"p_d order spectrum, {name}"]
        assert list(orders[[8, 17]]) == [9, 18]                 # orders 1 .. 36
        assert amplitude[8] == pytest.approx(ripple_bar, abs=1e-3)        # bar at f_r
        assert amplitude[17] == pytest.approx(ripple_bar / 2, abs=1e-3)   # bar at 2 f_r
        assert np.max(np.delete(amplitude, [8, 17])) < 1e-3
        angle, swash = data[f"swash angle alpha [deg], {name}"]
        swash_deg = 0.05 if name == "V1" else 0.5
        assert np.max(np.abs(swash - 12.7 - swash_deg * np.sin(9 * np.radians(angle) + 0.3))) < 1e-4
        # delivered flow Q = m / rho(p_1M) in L/min, rho from seed Eq. 2
        angle, flow = data[f"delivered flow Q_1M [L/min], {name}"]
        theta = np.radians(angle)
        expected = (1.2 + 0.05 * np.sin(9 * theta)) / mixture_density(
            pressure_of(theta, ripple_bar)) * 60e3
        assert flow == pytest.approx(expected, rel=1e-5)


def test_kept_result_holds_the_checked_and_plotted_variables(circuit):
    case = synthetic("V1", circuit)
    check = SimpleNamespace(variable="pump.delivery_cavity.p",
                            variables=["pump.delivery_cavity.p"])   # what _kept_result reads
    kept = _kept_result(case.result, Case("V1", circuit, {}, {}, {}, [check]))
    assert kept.output_names[0] == "pump.delivery_cavity.p"
    assert set(kept.names) == set(case.result.names)
    assert np.array_equal(kept["delivery.p"], case.result["delivery.p"])
    # one name per signal: delivery_hose.p is the same pressure as delivery.p, not kept twice
    both = Result(t=np.zeros(1), states=np.empty((1, 0)), outputs=np.ones((1, 2)), state_names=(),
                  output_names=("delivery.p", "delivery_hose.p"), aliases={}, node_aliases={},
                  parameters={})
    assert signal_names(both) == ["delivery.p"]


def test_default_output_folder_is_named_after_the_report():
    assert default_output_folder("circuits/seed/report.yaml") == Path("report_output/seed")
    assert default_output_folder("studies/bench.yaml") == Path("report_output/bench")


def test_report_writes_results_and_figures_into_the_output_folder(tmp_path, capsys):
    report = run_report("tests/data/report/report.yaml", quick=True, workers=1,
                        backend="scipy", output=tmp_path / "out")
    assert isinstance(report, Report) and set(report.results) == {"lag"}
    csv = (tmp_path / "out" / "lag.csv").read_text().splitlines()
    assert csv[0].split(",") == ["time", "lag.output", "lagged"]   # the checked variables
    assert len(csv) == len(report.results["lag"].t) + 1
    assert (tmp_path / "out" / "fig01_fluid.png").read_bytes().startswith(PNG_SIGNATURE)
    assert any("fig08_delivery_pressure.png: skipped" in note for note in report.notes)
    # the command prints the table, then the files written and the skipped figures
    assert main(["report", "tests/data/report/report.yaml", "--quick", "--workers", "1",
                 "--backend", "scipy", "--output", str(tmp_path / "cli")]) == 0
    out = capsys.readouterr().out
    assert out.index("lagged amplitude") < out.index(f"wrote 2 files to {tmp_path / 'cli'}")
    assert str(tmp_path / "cli" / "lag.csv") in out and "skipped" in out


def test_a_panel_whose_signal_is_missing_is_noted_and_the_figure_still_drawn(circuit, tmp_path):
    controlled = synthetic("A1_ideal_kinematic", circuit, ripple_bar=1.0)
    result = controlled.result   # a circuit without the pump's delivery orifice: no m_1M
    keep = [k for k, name in enumerate(result.output_names)
            if name != "pump.delivery_passage.m_flow"]
    controlled.result = Result(t=result.t, states=result.states, outputs=result.outputs[:, keep],
                               state_names=(), output_names=tuple(result.output_names[k]
                                                                  for k in keep),
                               aliases={}, node_aliases={}, parameters=result.parameters)
    figures = write_figures([synthetic("V1", circuit), controlled], tmp_path)
    data = figures.data["fig11-20_A1_ideal_kinematic.png"]
    assert "pump.delivery_passage.m_flow" in data["not drawn: delivered flow Q_1M [L/min]"]
    assert "p_d order spectrum, A1_ideal_kinematic" in data
    assert (tmp_path / "fig11-20_A1_ideal_kinematic.png").read_bytes().startswith(PNG_SIGNATURE)
