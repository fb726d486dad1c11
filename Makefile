# The two set-up commands of the README: `make demo` and `make test`.
# Each creates .venv if needed. torch is pinned first: the CPU wheel lies on local disk, while an
# unpinned torch would pull a CUDA build of several GB.
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
WARM := $(VENV)/.warm

.PHONY: demo test warm lint clean

$(STAMP): pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q torch==2.13.0
	$(PY) -m pip install -q -e ".[dev,rllib]"
	touch $(STAMP)

# Compiles the numba kernels once with a progress line (minutes cold; numba's cache keeps
# them), so that the first run does not sit silent. Again only after an edit of the package.
$(WARM): $(STAMP) $(shell find subsearch_env -name '*.py')
	$(PY) -m subsearch_env.warmup
	touch $(WARM)

warm: $(WARM)

demo: $(WARM)
	$(VENV)/bin/subsearch demo --out runs/demo

test: $(WARM)
	$(PY) -m pytest

lint: $(STAMP)
	$(VENV)/bin/ruff check .

clean:
	rm -rf $(VENV) runs
