"""The tests. Imported before any conftest, so before numpy: one BLAS/OpenMP thread per test
process, as every stage computes (jattn/execution.py). The pytest-xdist workers take a core
each already; a second thread per process on two cores only contends with them."""

import os

for _variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")
