"""The seed bench's report file (the README's main job): it parses, every check
names variables its circuit has, and every row is either judged by a band or
shows a figure to compare with, so the reproduction command cannot fail on a
typo after a long run."""
import hydronet
from hydronet.report import load_report

# section 13.4 asks these to be reported, with no band
REPORTED_ONLY = ("AC-4", "AC-5")


def test_seed_report_checks_name_variables_of_their_circuits():
    title, cases = load_report("circuits/seed/report.yaml")
    assert "Seed test bench" in title
    assert {"V1", "V2", "S1", "S2"} <= {case.name for case in cases}
    assert any(case.name.startswith("A1") for case in cases)
    compiled_circuits = {}
    for case in cases:
        if case.circuit not in compiled_circuits:
            compiled = hydronet.load(case.circuit).compile(backend="scipy")
            compiled_circuits[case.circuit] = (
                set(compiled.generated.state_names) | set(compiled.generated.output_names)
                | set(compiled.generated.aliases) | set(compiled.model.flat.node_aliases))
        known = compiled_circuits[case.circuit]
        missing = [name for check in case.checks for name in check.variables
                   if name not in known]
        assert not missing, f"{case.name}: checks name unknown variables {missing}"
        for check in case.checks:
            judged = check.bounds is not None or (check.expected is not None
                                                  and check.tolerance is not None)
            # a row without a band still shows what to compare with (the prototype's
            # or the paper's figure), unless section 13.4 asks only for the figure
            assert (judged or check.expected is not None or check.paper is not None
                    or check.quantity.startswith(REPORTED_ONLY)), \
                f"{case.name}: '{check.quantity}' has no band and nothing to compare with"
