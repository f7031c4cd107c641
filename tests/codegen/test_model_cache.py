"""The cache of reduced and generated models: a second compile skips sympy,
gives the same source, and a change in the circuit is a different entry."""
import hydronet

EXAMPLE = "circuits/examples/orifice_discharge.yaml"


def test_second_compile_comes_from_the_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("HYDRONET_NO_CACHE", raising=False)
    first = hydronet.load(EXAMPLE).compile(backend="scipy")
    entries = sorted(p.name.split(".", 1)[1] for p in (tmp_path / "models").glob("*.pickle"))
    assert entries == ["generated.pickle", "reduced.pickle"]   # one entry, in two parts
    model = hydronet.load(EXAMPLE)
    import hydronet.model as model_module

    def reduce_again(flat):
        raise AssertionError("the second compile reduced the model again")

    monkeypatch.setattr(model_module, "reduce_system", reduce_again)
    second = model.compile(backend="scipy")
    assert second.source == first.source
    assert second.reduced.flat is model.flat   # read from its part when asked for
    assert second.reduced.states[0].name == "chamber.p"
    result = second.simulate(t_end=0.01)
    assert abs(result.final("chamber.p") - first.simulate(t_end=0.01).final("chamber.p")) == 0.0


def test_a_changed_circuit_is_a_new_entry_and_a_broken_entry_is_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("HYDRONET_NO_CACHE", raising=False)
    hydronet.load(EXAMPLE).compile(backend="scipy")
    hydronet.load(EXAMPLE, overrides={"chamber.V": "1 L"}).compile(backend="scipy")
    entries = sorted((tmp_path / "models").glob("*.generated.pickle"))
    assert len(entries) == 2
    for entry in entries:
        entry.write_bytes(b"not a pickle")
    compiled = hydronet.load(EXAMPLE).compile(backend="scipy")
    assert compiled.simulate(t_end=0.01).success


def test_a_lost_reduced_part_is_rebuilt_when_asked_for(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("HYDRONET_NO_CACHE", raising=False)
    first = hydronet.load(EXAMPLE).compile(backend="scipy")
    for part in (tmp_path / "models").glob("*.reduced.pickle"):
        part.unlink()
    second = hydronet.load(EXAMPLE).compile(backend="scipy")   # simulates without it
    assert second.simulate(t_end=0.01).success
    assert [s.name for s in second.reduced.states] == [s.name for s in first.reduced.states]
