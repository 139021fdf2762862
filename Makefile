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
# Code is an input of every artifact: a change to it reruns what it could have changed.
SOURCES := $(shell find jattn -name '*.py' 2>/dev/null)
# Config enters per section: $(RUNDIR)/.config/<section>.yaml is rewritten only when that
# section's resolved values change, so editing one section reruns only the stages that read it
# and those downstream of them.
SECTION_NAMES := run world babble forward_model point curve caregiver collect rbfn evaluate render
STAMPS := $(foreach name,$(SECTION_NAMES),$(RUNDIR)/.config/$(name).yaml)
section = $(foreach name,$(1),$(RUNDIR)/.config/$(name).yaml)

.PHONY: all test figures lint bench bench-seeds clean venv FORCE

all: $(RUNDIR)/evaluation.npz $(RUNDIR)/reach_curve.npz figures

venv: $(INSTALLED)

$(INSTALLED): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[test]'
	touch $@

# Runs on every make (even `make -n`: it only writes stamps, so a dry run shows the real
# plan); a stamp whose section did not change keeps its time.
$(STAMPS) &: FORCE $(INSTALLED)
	+@$(BIN)/python -m jattn.sections $(CONFIG) $(RUNDIR)

$(RUNDIR)/babble.npz: $(call section,run world babble) $(SOURCES) $(INSTALLED)
	$(JATTN) babble $(COMMON)

$(RUNDIR)/reach_model.npz: $(RUNDIR)/babble.npz $(call section,run world babble forward_model) $(SOURCES)
	$(JATTN) train-reach $(COMMON)

# Also writes figures/fig2*.png.
$(RUNDIR)/pointing.npz: $(RUNDIR)/reach_model.npz $(call section,run world point) $(SOURCES)
	$(JATTN) point $(COMMON)

# Also writes figures/fig4.png and fig5.png.
$(RUNDIR)/headpose.npz: $(RUNDIR)/pointing.npz $(RUNDIR)/reach_model.npz \
		$(call section,run world point caregiver collect) $(SOURCES)
	$(JATTN) collect-headpose $(COMMON)

# Also writes figures/fig6.png.
$(RUNDIR)/rbfn.npz: $(RUNDIR)/headpose.npz $(call section,run rbfn) $(SOURCES)
	$(JATTN) train-rbfn $(COMMON)

# Also writes figures/fig7.png and report.md (which reads every artifact above).
$(RUNDIR)/evaluation.npz: $(RUNDIR)/rbfn.npz $(RUNDIR)/headpose.npz $(RUNDIR)/reach_model.npz \
		$(RUNDIR)/pointing.npz $(RUNDIR)/babble.npz \
		$(call section,run world point caregiver rbfn evaluate) $(SOURCES)
	$(JATTN) evaluate $(COMMON)

# Babbles on its own (up to curve.budgets' largest, per seed); also writes figures/reach_curve.png.
$(RUNDIR)/reach_curve.npz: $(call section,run world babble forward_model point curve) $(SOURCES)
	$(JATTN) reach-curve $(COMMON)

figures: $(RUNDIR)/figures/observer.png

$(RUNDIR)/figures/observer.png: $(call section,run world render) $(SOURCES)
	$(JATTN) render $(COMMON)

test: $(INSTALLED)
	$(BIN)/python -m pytest -q
	$(BIN)/ruff check jattn tests benchmarks

lint: $(INSTALLED)
	$(BIN)/ruff check jattn tests benchmarks

bench: $(INSTALLED) $(RUNDIR)/reach_model.npz $(RUNDIR)/rbfn.npz
	$(BIN)/python benchmarks/bench_perception.py --config $(CONFIG)
	$(BIN)/python benchmarks/bench_reach.py --config $(CONFIG) --run $(RUN)
	$(BIN)/python benchmarks/bench_attention.py --config $(CONFIG) --run $(RUN)

# Pointing over 20 babbling seeds (babble -> train-reach -> point each); about 8 min on 2 cores.
bench-seeds: $(INSTALLED)
	$(BIN)/python benchmarks/bench_pointing_seeds.py --config $(CONFIG) --seeds 0-19 --jobs 2

clean:
	rm -rf runs/$(RUN)
