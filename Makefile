# jattn: the pipeline as file targets. `make all` and `make test` work on a fresh machine:
# the virtual environment is itself a target.
PYTHON ?= python3
# stages.mk makes several figures with one recipe (grouped targets, `&:`): GNU Make 4.3 or later.
ifeq ($(filter grouped-target,$(.FEATURES)),)
$(error GNU Make 4.3 or later is needed (this is $(MAKE_VERSION)): it makes several files with one recipe)
endif
# Independent rules at once, without typing -j: reach-curve, the figures and compare-learners run
# beside the babble -> ... -> collect-headpose -> train-rbfn -> evaluate chain.
# Output is grouped per rule (--output-sync): a stage's lines appear together when it ends, and
# its progress bar, which needs a terminal, is not drawn. A -j given on the command line wins
# (make 4.3 lets it override this; 4.4 shows it in MAKEFLAGS, which this checks); `make -j1` runs
# one rule at a time. Goals that are one recipe (test, lint, benches, sweeps, active, video...)
# keep their live output: nothing beside them could run anyway. A stage splits its own work over
# processes too (--jobs, joblib); the rules make runs side by side share the cores through core
# leases (jattn/core/cores.py: a file lock per core in $(RUNS)/.cores), so that two stages of two
# workers each compute two at a time, never four.
NPROC := $(or $(shell nproc 2>/dev/null),2)
SERIAL_GOALS := test lint bench bench-seeds bench-sweep seeds sensitivity tune-learners active video \
  registry venv clean measurements docs-check
ifeq ($(filter -j% --jobs%,$(MAKEFLAGS)),)
ifneq ($(filter-out $(SERIAL_GOALS),$(or $(MAKECMDGOALS),all)),)
# Two rules more than cores: the stages off the critical path (reach-curve, compare-learners) wait
# for cores the chain leaves idle (core leases), and must not hold the make slot its next stage needs.
MAKEFLAGS += --jobs=$(shell expr $(NPROC) + 2) --output-sync=target
SIDE_BY_SIDE := yes
endif
endif
CONFIG ?= configs/default.yaml
# The run folder is the config's run.name, as for `jattn --config CONFIG`. It is read before the
# virtual environment exists (make -n on a fresh clone), by a reader of the standard library
# only (jattn/make/run_name.py); the stamp rule checks it against the full loader before any
# stage. RUN=NAME on the command line names another folder.
ifeq ($(origin RUN),undefined)
RUN := $(shell $(PYTHON) -B -m jattn.make.run_name $(CONFIG))
ifeq ($(RUN),)
$(error make could not read run.name from $(CONFIG) (the line above says why); pass RUN=NAME)
endif
RUN_CHECK := $(RUN)
endif
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed
JATTN := $(BIN)/jattn
# The runs folder: this checkout's runs/, or $JATTN_RUNS as jattn reads it (docs/layout.md); the
# commands make runs are told the same folder.
RUNS := $(or $(JATTN_RUNS),runs)
export JATTN_RUNS := $(abspath $(RUNS))
RUNDIR := $(RUNS)/$(RUN)
ifdef SIDE_BY_SIDE
export JATTN_CORE_LEASES := $(JATTN_RUNS)/.cores
# Off the critical path (babble -> ... -> evaluate -> report): these fill the cores it leaves idle
# (private: the stages they depend on, made for them, keep their own priority).
$(RUNDIR)/reach_curve.npz $(RUNDIR)/learners.npz $(RUNDIR)/learners_tuning.npz: \
  private JATTN := JATTN_CORE_PRIORITY=later $(JATTN)
endif
COMMON := --config $(CONFIG) --run $(RUN)
# Code enters per rule: each rule of stages.mk depends on the jattn/**/*.py files its command can
# run (found from their imports by jattn/make/sources.py: the CLI, the stage's module and what it
# imports, or the figure code of a redraw rule) and the data/ files those read, so an edit reruns
# only what it could have changed: a plot's colour redraws that figure, a learner reruns Fig. 8.
# Config enters per section: $(RUNDIR)/.config/<section>.yaml is rewritten only when that
# section's resolved values change, so editing one section reruns only the stages that read it
# and those downstream of them. The per-stage and per-figure rules, SECTION_NAMES and
# STAGE_TARGETS come from the stage registry (jattn/registry.py) through stages.mk; after an
# import is added or removed, `make registry` rewrites it (a test says when it is stale).
# Defined before stages.mk is read: its rules' prerequisites expand `section` as they are read.
section = $(foreach name,$(1),$(RUNDIR)/.config/$(name).yaml)
include stages.mk
.DEFAULT_GOAL := all
STAMPS := $(foreach name,$(SECTION_NAMES),$(RUNDIR)/.config/$(name).yaml)

.PHONY: all test figures fig8 tune-learners active video lint bench bench-seeds bench-sweep seeds sensitivity calibration calibration-worlds paper-seeds registry clean venv \
  eyes eyes-run eyes-seeds \
  measurements docs-check

# Ends with report.md: evaluate writes it, and its rule in stages.mk draws it again once
# compare-learners (Fig. 8) has added its section.
all: $(STAGE_TARGETS)

# Fig. 8 measured: the three learners, each seed its own world and people.
fig8: $(FIGURES_compare_learners) $(RUNDIR)/report.md

# The run's report.md has a section for each of active and tune-learners, which are not in
# `make all`: after either, it is drawn again if the run has one and it is older than the
# artifact (so a second `make active` writes nothing).
redraw_report_after = @if [ -f $(RUNDIR)/evaluation.npz ] && [ $(RUNDIR)/report.md -ot $(1) ]; then \
  $(JATTN) draw evaluate $(COMMON); fi

# Beyond the paper: Nico chooses which toy to point at, and when to stop (runs/<run>/active.*,
# figures/active_curve.png). Not in `make all`. A file target (stages.mk): it reruns only when its
# code, config sections or forward model changed.
active: $(TARGET_active) $(FIGURES_active)
	$(call redraw_report_after,$(TARGET_active))

# The same search of every learner's unsourced constants (tuning.seeds); its winners are written
# to data/learners_tuned.yaml (which configs/default.yaml extends) for compare-learners, never
# typed by hand -- from the default config only: another config's search writes them beside its
# run (runs/<run>/learners_tuned.yaml), for a config of its own to extend. Not in `make all`; a
# file target, like active. Killed, it resumes where it stopped (each candidate's curves are
# cached in the runs folder).
TUNED_CONFIG := $(if $(filter configs/default.yaml,$(CONFIG)),data/learners_tuned.yaml,$(RUNDIR)/learners_tuned.yaml)
tune-learners: $(TARGET_tune_learners)
	$(BIN)/python -m jattn.make.tuned $(RUNDIR) $(TUNED_CONFIG)
	$(call redraw_report_after,$(TARGET_tune_learners))

# Films of the run (runs/<run>/videos/*.mp4): one robot-led episode per caregiver style -- the
# one Fig. 4 shows -- each followed by a closed-loop trial with the same caregiver. Not in
# `make all`. Its names depend on the episodes it picks, so a stamp stands for them: it reruns
# when the episodes, the networks, the world, the render settings or the code that replays and
# draws them changed.
VIDEO_STAMP := $(RUNDIR)/videos/.made
video: $(VIDEO_STAMP)
$(VIDEO_STAMP): $(TARGET_collect_headpose) $(TARGET_train_rbfn) $(call section,run world point caregiver collect rbfn render) \
  $(SOURCES_collect_headpose) $(wildcard jattn/figures/video*.py)
	$(JATTN) video $(COMMON) --closed-loop
	@touch $@

venv: $(INSTALLED)

# Every rule that runs $(JATTN) or $(BIN)/... has this upstream (directly, through the config
# stamps, or through the artifacts of the stages that have it), so it is made first, and once.
# CONSTRAINTS=constraints.txt installs the exact versions the measured figures were made with
# (constraints.txt); by default the newest the package index allows, within pyproject.toml's ranges.
CONSTRAINTS ?=
$(INSTALLED): pyproject.toml $(CONSTRAINTS)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check $(if $(CONSTRAINTS),-c $(CONSTRAINTS)) \
	  -e '.[test,cluster]'
	touch $@

# Runs when a config file (the config, one beside it that it may extend, the tuning's winners) is newer than the
# stamps; a stamp whose section did not change keeps its time, so only the stages that read a
# changed section rerun. `make -n` writes nothing: after a config edit its plan shows every stage
# that reads any section, as it cannot know which section changed without writing the stamps.
# The tuning's winners too: the default config extends data/learners_tuned.yaml.
CONFIG_FILES := $(sort $(CONFIG) $(wildcard $(dir $(CONFIG))*.yaml) $(wildcard data/learners_tuned.yaml $(TUNED_CONFIG)))
$(STAMPS) &: $(CONFIG_FILES) $(INSTALLED)
	@$(BIN)/python -m jattn.make.stamps $(CONFIG) $(RUNDIR) $(RUN_CHECK)

# After a change to the registry: `make registry` rewrites stages.mk (a test checks it is current).
registry: $(INSTALLED)
	$(BIN)/python -m jattn.make.rules > stages.mk

# Every figure of `make all` (figures/*.png), with the stages they are drawn from.
figures: $(filter $(RUNDIR)/figures/%,$(STAGE_TARGETS))

# docs/measurements.md and the README's generated blocks, from the default run's artifacts, the sweeps
# around it and benchmarks/results/ (jattn/docs/measurements.py): after `make all`, the sweeps or
# a benchmark. docs-check: the docs' links, citations and commands exist, and the page is not older
# than the sources on this machine.
measurements: $(INSTALLED)
	$(BIN)/python -m jattn.docs.measurements

docs-check: $(INSTALLED)
	$(BIN)/python -m pytest -q -n 0 tests/test_docs.py
	$(BIN)/python -m jattn.docs.measurements --check

test: $(INSTALLED)
	$(BIN)/python -m pytest -q --durations=15
	$(BIN)/ruff check jattn tests benchmarks
	$(BIN)/lint-imports

lint: $(INSTALLED)
	$(BIN)/ruff check jattn tests benchmarks
	$(BIN)/lint-imports

bench: $(INSTALLED) $(RUNDIR)/reach_model.npz $(RUNDIR)/rbfn.npz
	$(BIN)/python benchmarks/bench_perception.py --config $(CONFIG)
	$(BIN)/python benchmarks/bench_reach.py --config $(CONFIG) --run $(RUN)
	$(BIN)/python benchmarks/bench_attention.py --config $(CONFIG) --run $(RUN)

# Pointing over 20 babbling seeds (babble -> train-reach -> point each).
bench-seeds: $(INSTALLED)
	$(BIN)/python benchmarks/bench_pointing_seeds.py --config $(CONFIG) --seeds 0-19 --jobs 2

# The whole pipeline over five seeds (configs/sweeps/seeds.yaml) -> runs/seeds/sweep.{csv,yaml};
# a rerun does only what is missing. JOBS points at once. Both sweeps are read by the run's
# report.md, redrawn after them when that run exists. CONFIG's sweeps go to runs/seeds and
# runs/caregiver for the default run, to runs/<run>-seeds and runs/<run>-caregiver for another
# (where its report looks: jattn/figures/sweep_report.py).
JOBS ?= 2
SWEEP_PREFIX := $(if $(filter default,$(RUN)),,$(RUN)-)
REDRAW_REPORT := if [ -f $(RUNDIR)/evaluation.npz ]; then $(JATTN) draw evaluate $(COMMON); fi
seeds: $(INSTALLED)
	$(JATTN) sweep configs/sweeps/seeds.yaml --config $(CONFIG) --name $(SWEEP_PREFIX)seeds --jobs $(JOBS)
	@$(REDRAW_REPORT)

# Each invented caregiver parameter varied alone, five seeds, new people per seed
# (configs/sweeps/caregiver.yaml) -> runs/caregiver/sweep.{csv,yaml} and figures/<axis>.png.
sensitivity: $(INSTALLED)
	$(JATTN) sweep configs/sweeps/caregiver.yaml --config $(CONFIG) --name $(SWEEP_PREFIX)caregiver --jobs $(JOBS)
	@$(REDRAW_REPORT)

# Her eyes too (docs/eyes.md): the default world with her eyes drawn and read by Nico's foveal
# cameras, every protocol for each network input, a moved-seat set (configs/eyes.yaml) ->
# runs/eyes/; and over seeds 0-2 (configs/sweeps/eyes_seeds.yaml) -> runs/eyes-seeds/. Not part of
# `make all`: it costs more than a tenth of its time.
eyes: $(INSTALLED)
	$(MAKE) CONFIG=configs/eyes.yaml eyes-run
eyes-run: $(TARGET_evaluate)
	$(JATTN) draw evaluate $(COMMON)
eyes-seeds: $(INSTALLED)
	$(JATTN) sweep configs/sweeps/eyes_seeds.yaml --jobs $(JOBS)

# Which world gives the paper's numbers (docs/calibration.md): the invented caregiver parameters
# history-matched against the paper's table (configs/calibrations/doniec2006.yaml) -> runs/calibration/
# (calibration.yaml, figures/calibration.png, fitted.yaml, worlds.yaml); then Fig. 8's race in
# five worlds it does not rule out beside the default's (runs/calibration-worlds/); and the
# fitted world, configs/paper.yaml, rendered over seeds 0-2 (runs/paper-seeds/). Not part of
# `make all`: together they cost several times its time.
calibration: $(INSTALLED)
	$(JATTN) calibrate configs/calibrations/doniec2006.yaml --jobs $(JOBS)
calibration-worlds: $(INSTALLED)
	$(JATTN) sweep runs/calibration/worlds.yaml --jobs $(JOBS)
paper-seeds: $(INSTALLED)
	$(JATTN) sweep configs/sweeps/seeds.yaml --config configs/paper.yaml --name paper-seeds --seeds 0-2 --jobs $(JOBS)

# Speed-up of `jattn sweep --jobs 2` over `--jobs 1` on the ci pipeline over seeds 0-3.
bench-sweep: $(INSTALLED)
	$(BIN)/python benchmarks/bench_sweep.py

clean:
	rm -rf $(RUNDIR)
