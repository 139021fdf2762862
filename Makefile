# jattn: the pipeline as file targets. `make all` and `make test` work on a fresh machine:
# the virtual environment is itself a target.
PYTHON ?= python3
CONFIG ?= configs/default.yaml
RUN ?= $(basename $(notdir $(CONFIG)))
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed
JATTN := $(BIN)/jattn
RUNDIR := runs/$(RUN)
COMMON := --config $(CONFIG) --run $(RUN)
# Code and configs are inputs of every artifact: a change to either reruns what it could have
# changed (a config may extend another, so all of configs/ counts).
SOURCES := $(shell find jattn -name '*.py' 2>/dev/null) $(wildcard configs/*.yaml)

.PHONY: all test figures lint bench clean venv

all: $(RUNDIR)/headpose.npz $(RUNDIR)/reach_curve.npz figures

venv: $(INSTALLED)

$(INSTALLED): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[test]'
	touch $@

$(RUNDIR)/babble.npz: $(SOURCES) $(INSTALLED)
	$(JATTN) babble $(COMMON)

$(RUNDIR)/reach_model.npz: $(RUNDIR)/babble.npz $(SOURCES) $(INSTALLED)
	$(JATTN) train-reach $(COMMON)

# Also writes figures/fig2*.png.
$(RUNDIR)/pointing.npz: $(RUNDIR)/reach_model.npz $(SOURCES) $(INSTALLED)
	$(JATTN) point $(COMMON)

# Also writes figures/fig4.png and fig5.png.
$(RUNDIR)/headpose.npz: $(RUNDIR)/pointing.npz $(RUNDIR)/reach_model.npz $(SOURCES) $(INSTALLED)
	$(JATTN) collect-headpose $(COMMON)

# Babbles on its own (up to curve.budgets' largest, per seed); also writes figures/reach_curve.png.
$(RUNDIR)/reach_curve.npz: $(SOURCES) $(INSTALLED)
	$(JATTN) reach-curve $(COMMON)

figures: $(RUNDIR)/figures/observer.png

$(RUNDIR)/figures/observer.png: $(SOURCES) $(INSTALLED)
	$(JATTN) render $(COMMON)

test: $(INSTALLED)
	$(BIN)/python -m pytest -q
	$(BIN)/ruff check jattn tests benchmarks

lint: $(INSTALLED)
	$(BIN)/ruff check jattn tests benchmarks

bench: $(INSTALLED) $(RUNDIR)/reach_model.npz
	$(BIN)/python benchmarks/bench_perception.py --config $(CONFIG)
	$(BIN)/python benchmarks/bench_reach.py --config $(CONFIG) --run $(RUN)

clean:
	rm -rf runs/$(RUN)
