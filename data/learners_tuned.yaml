# The winners of `jattn tune-learners`, written by `make tune-learners` (python -m jattn.make.tuned):
# rerun the search instead of editing. configs/default.yaml extends this file; learners.<name> in
# a config overrides a winner key by key (docs/learners.md, Tuning).
# No search has been written here yet: the learners run with their modules' defaults.
tuned:
  tuning: ''
  world: ''
