"""The seed bench's report file (the README's main job): it parses, and every
check names a variable the V1 model has, so the reproduction command cannot
fail on a typo after a long run."""
import hydronet
from hydronet.report import load_report


def test_seed_report_checks_name_variables_of_their_circuits():
    title, cases = load_report("circuits/seed/report.yaml")
    assert "Seed test bench" in title and cases
    for case in cases:
        compiled = hydronet.load(case.circuit).compile()
        known = (set(compiled.generated.state_names) | set(compiled.generated.output_names)
                 | set(compiled.reduced.aliases) | set(compiled.model.flat.node_aliases))
        missing = [check.variable for check in case.checks if check.variable not in known]
        assert not missing, f"{case.name}: checks name unknown variables {missing}"
        assert all(check.expected is not None and check.tolerance is not None
                   for check in case.checks), f"{case.name}: every check needs a band"
