"""Acceptance reports: run the cases of a study and judge each figure.

A report file lists cases (each a circuit file, how long to simulate it, and
a shorter ``quick`` variant for CI) and, for each case, checks: a figure
measured on the result, the paper's value, the value expected from the
specification and its tolerance. `run_report` simulates every case (one
process per core), measures every figure over the last whole shaft
revolutions (hydronet.analysis.ripple) and says pass or fail.

    schema_version: 1
    report: Seed test bench
    window: {revolutions: 2, shaft_speed: 1500 rpm, pistons: 9}
    cases:
      V1:
        circuit: V1.yaml
        simulate: {t_end: 0.3 s, max_step: 20 us}
        quick: {t_end: 0.05 s, revolutions: 1}
        checks:
          - {quantity: mean delivery pressure, value: mean(hose.p), unit: bar,
             paper: 150, expected: 150, tolerance: 0.5}
          - {quantity: delivery pressure ripple at f_r, value: "order(hose.p, 9)",
             unit: bar, expected: 2.24, tolerance: 40%}

Figures: mean, ptp, half_ptp, rms, min, max, final of a variable, and
order(variable, k), the amplitude of shaft order k. A tolerance is absolute in
the check's unit, or relative to the expected value when written with '%'.
A quick run is measured but not judged: its window is not at steady state.

Step-test figures (PUMP_MODEL.md section 13.3, hydronet.analysis.steps) name
the time of the input step and, for what follows it, the settle window
(times with a unit, or numbers in s); start and end values are means over the
case's window of whole revolutions:

    value_before(x, STEP)            mean of x over the window that ends at STEP
    value_after(x, STEP, SETTLE)     mean of x over the window that ends at STEP + SETTLE
    time_10(x, STEP, SETTLE)         time after STEP at which x has covered 10 % of
    time_90(x, STEP, SETTLE)           its change from value_before to value_after (90 %)
    rise_time(x, STEP, SETTLE)       time_90 - time_10, the 10-90 % rise (or fall) time
    excursion_min(x, STEP, SETTLE)   min and max of x in [STEP, STEP + SETTLE]
    excursion_max(x, STEP, SETTLE)

e.g. ``value: "rise_time(swash_plate.phi, 0.15 s, 0.25 s)"``. A value may
also be the ratio of two figures, ``"FIGURE / FIGURE"`` (unit 1): the
upstroke/destroke asymmetry is ``"rise_time(x, 0.15 s, 0.25 s) / rise_time(x,
0.4 s, 0.2 s)"``. The tolerance ``order of magnitude`` passes a measured value
within a factor sqrt(10) (half a decade) of the expected one, and a tolerance
``[low, high]`` one inside these limits (in the check's unit; null leaves a
side open: ``[1, null]``). A check may say ``explain: "why"``: where this
parameter set's physics puts a figure outside its band (PUMP_MODEL.md section
12, A30), the row shows "outside, explained [k]", the reason is printed under
the table, and the report still passes. A quick run does
not reach the steps: a check that reads times after its end is left out of the
table and named in the report's notes.

Active-control figures of one run (hydronet.analysis.active_control, PUMP_MODEL.md
13.4), usable in any case: upstroke_slope(x) and destroke_slope(x), the largest
d(x)/dt and -d(x)/dt over the window (AC-2), slope_ratio(x) = their ratio;
dominant_order(x), the shaft order of the largest oscillation of x with the drift of
its mean removed (AC-0: 9 for a signal at f_r of a 9-piston pump); drift(x), the
trend per revolution of the mean or the peak-to-peak of x over the window's revolutions
as a fraction of their peak-to-peak (ripple.periodic_steady: a periodic window has at
most 0.02; needs 2 revolutions), and drift(x, N) the same over the last N revolutions
(a trend through more revolutions tells a mean still settling from the scatter of a
stick-slip swash plate from one revolution to the next).

Scans and references (the study of section 13.4). A case may carry a parameter grid
and an uncontrolled reference run:

    A1_real:
      circuit: A1_real.yaml
      simulate: {t_end: 1.0 s}
      scan: {active_control_amplitude: [0.1, 0.5], active_control_phase: "0..345 deg step 15"}
      reference: {active_control_amplitude: 0}
      checks:
        - {quantity: best p_d fundamental reduction, unit: "%", tolerance: [40, null],
           value: "largest(reduction(order(delivery.p, 9)))"}
        - {quantity: swash 1/2 ptp at that psi, unit: deg, at: {active_control_amplitude: 0.5},
           value: "at_largest(reduction(order(delivery.p, 9)), half_ptp(swash_plate.phi))"}

`scan:` maps run-time parameters of the circuit to a list of values (numbers in SI
or quantities) or a range "START..STOP [UNIT] step STEP" (STOP included); the runs
are every combination (the last parameter varies fastest). `reference:` gives the
run-time parameters of one more run, the uncontrolled run at the same operating
point (the circuit's defaults otherwise; not combined with the scan). All runs go
through hydronet.sweep: one compiled model, `workers` processes (default: all
cores), no recompilation. A check of such a case reads, for each scan point, an
expression of figures of that run:

    FIGURE               any figure above (mean(x), order(x, k), slope_ratio(x), ...)
    reduction(FIGURE)    1 - FIGURE / FIGURE of the reference run (unit "%" gives percent)
    change(FIGURE)       FIGURE - FIGURE of the reference run
    reference(FIGURE)    FIGURE of the reference run
    parameter(NAME)      the run's value of a parameter (SI), e.g. the scanned one
    case(OTHER, F)       F of the study case OTHER at the same scan point (OTHER must
                         scan no parameter this case does not, and run every point read)
    lesser(F, G), greater(F, G)   the smaller / larger of two (e.g. of two margins)
    F / G, F / QUANTITY  a ratio; the slash follows a closing parenthesis, so that a
                         constant keeps the slash of its unit: mean(m) / 868 kg/m^3

and takes it over the scan points with

    largest(F), smallest(F)              the largest / smallest value
    at_largest(F, G), at_smallest(F, G)  G at the point where F is largest / smallest

(a ratio of two of these is allowed). `at: {parameter: value or [values], ...}`
keeps only those scan points; an expression that reads one run with no largest(...)
around it needs `at:` to leave exactly one point. The row's note names the point
chosen ("at active_control_phase = 345 deg"; the axes `at:` fixes are left out). A
run that fails turns the rows that read it into errors naming the point. A quick
report does not run study cases (a scan is tens of runs over the full settle time):
it names each in a note instead. With an output folder, a study case writes
CASE_scan.csv, one line per run (reference first) with every figure read (SI); with
`plot: {parameter: value, ...}` it runs that point once more, keeps its trajectory
(CASE.csv) and hands it to hydronet.plots (an A1 case is drawn against case V1).

Output: with an output folder (`run_report(..., output=DIR)`, `hydronet report
FILE --output DIR`; the command's default is ./report_output/NAME, NAME the
report file's stem, or its folder's name when the stem is 'report', e.g.
./report_output/seed for circuits/seed/report.yaml) every case's result is
written as CASE.csv (time and the variables its checks and figures read, SI,
Result.to_csv) and the PNG figures of hydronet.plots beside them. Only those
variables travel back from the worker processes (`_kept_result`).

Where things live (each module imports only the ones above it in this list):
study_expressions (the tree of a study check's value), checks (Check, parsing a
check's value and tolerance), figures (measuring one run), study_grammar (scan:,
study check values, at:), cases (Case, load_report), studies (running and measuring
study cases through hydronet.sweep), table (Row, Report and its table), outputs (the
output folder: CSV files and figures), run (run_report).
"""
from .cases import Case, load_report
from .checks import ACTIVE_CONTROL_FIGURES, FIGURES, STEP_FIGURES, Check
from .figures import measure
from .outputs import _kept_result as _kept_result  # tests/test_plots.py
from .outputs import default_output_folder, write_outputs, write_scan_csv
from .run import run_report
from .studies import StudyRuns, measure_study, run_study
from .study_expressions import STUDY_FUNCTIONS
from .study_grammar import ScanAxis
from .table import Report, Row

__all__ = [
    "ACTIVE_CONTROL_FIGURES",
    "FIGURES",
    "STEP_FIGURES",
    "STUDY_FUNCTIONS",
    "Case",
    "Check",
    "Report",
    "Row",
    "ScanAxis",
    "StudyRuns",
    "default_output_folder",
    "load_report",
    "measure",
    "measure_study",
    "run_report",
    "run_study",
    "write_outputs",
    "write_scan_csv",
]
