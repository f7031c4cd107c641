"""The cache of reduced and generated models: a second compile skips sympy,
gives the same source, and a change in the circuit is a different entry."""
import hydronet

EXAMPLE = "circuits/examples/orifice_discharge.yaml"


def test_second_compile_comes_from_the_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("HYDRONET_NO_CACHE", raising=False)
    first = hydronet.load(EXAMPLE).compile(backend="scipy")
    entries = list((tmp_path / "models").glob("*.pickle"))
    assert len(entries) == 1
    model = hydronet.load(EXAMPLE)
    import hydronet.model as model_module

    def reduce_again(flat):
        raise AssertionError("the second compile reduced the model again")

    monkeypatch.setattr(model_module, "reduce_system", reduce_again)
    second = model.compile(backend="scipy")
    assert second.source == first.source
    assert second.reduced.flat is model.flat
    result = second.simulate(t_end=0.01)
    assert abs(result.final("chamber.p") - first.simulate(t_end=0.01).final("chamber.p")) == 0.0


def test_a_changed_circuit_is_a_new_entry_and_a_broken_entry_is_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("HYDRONET_NO_CACHE", raising=False)
    hydronet.load(EXAMPLE).compile(backend="scipy")
    hydronet.load(EXAMPLE, overrides={"chamber.V": "1 L"}).compile(backend="scipy")
    entries = sorted((tmp_path / "models").glob("*.pickle"))
    assert len(entries) == 2
    for entry in entries:
        entry.write_bytes(b"not a pickle")
    compiled = hydronet.load(EXAMPLE).compile(backend="scipy")
    assert compiled.simulate(t_end=0.01).success
