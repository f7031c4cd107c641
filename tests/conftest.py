"""Tests run on the reference backend unless they ask for another one, so that
every small model is not JIT-compiled; tests/solve/test_compiled_backend.py
exercises the compiled backend explicitly."""
import os

os.environ.setdefault("HYDRONET_BACKEND", "scipy")
