"""The race's learners, one module each: how each is made for a lane, what it is given there and
how it learns up to a checkpoint (``race/learner.Learner``). The registry (``race/registry``)
names them."""
