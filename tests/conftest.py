"""Tests run on the reference backend unless they ask for another one, so that
every small model is not JIT-compiled; tests/solve/test_compiled_backend.py
exercises the compiled backend explicitly. The model cache is off, so every
test really reduces and generates (tests/codegen/test_model_cache.py turns it
on in a folder of its own)."""
import os

os.environ.setdefault("HYDRONET_BACKEND", "scipy")
os.environ.setdefault("HYDRONET_NO_CACHE", "1")
