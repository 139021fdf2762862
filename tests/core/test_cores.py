"""Core leases (jattn/core/cores.py): no more units compute at once than there are leases, a
nested lease is the outer one, and a lease is free without JATTN_CORE_LEASES."""

import multiprocessing
import time

import pytest

from jattn.core import cores


def _hold(folder: str, seconds: float, started) -> None:
    import os

    os.environ[cores.LEASES_VARIABLE] = folder
    cores.cores = lambda: 1
    with cores.lease():
        started.set()
        time.sleep(seconds)


@pytest.fixture
def one_lease(tmp_path, monkeypatch):
    monkeypatch.setenv(cores.LEASES_VARIABLE, str(tmp_path))
    monkeypatch.setattr(cores, "cores", lambda: 1)
    return tmp_path


def test_a_unit_waits_for_the_lease_another_process_holds(one_lease):
    context = multiprocessing.get_context("spawn")
    started = context.Event()
    holder = context.Process(target=_hold, args=(str(one_lease), 1.0, started))
    holder.start()
    assert started.wait(30)
    began = time.perf_counter()
    with cores.lease():
        waited_s = time.perf_counter() - began
    holder.join()
    assert waited_s > 0.5  # it waited for the holder to finish


def test_a_lease_inside_a_lease_is_the_same_one(one_lease):
    with cores.lease(), cores.lease():  # one lease only: the inner does not wait for the outer
        pass
    assert cores.Leased(lambda x: x + 1)(1) == 2


def test_leases_are_free_without_the_variable(monkeypatch):
    monkeypatch.delenv(cores.LEASES_VARIABLE, raising=False)
    with cores.lease():
        pass


@pytest.mark.parametrize(("command", "jobs", "leased"), [
    ("reach-curve", None, False),  # its workers lease per task: the stage's own process holds none
    ("reach-curve", 1, True),  # its tasks run in its own process, under its lease
    ("babble", None, True),  # no workers: the stage's compute holds one
])
def test_a_stage_with_workers_holds_no_lease_of_its_own(one_lease, ci_config, monkeypatch, tmp_path, command,
                                                       jobs, leased):
    from jattn import execution, registry

    item = registry.stage(command)
    held = []

    class Module:
        @staticmethod
        def run(config, progress=None, **keywords):
            held.append(cores._held)
            raise RuntimeError("stop before the artifact")

    monkeypatch.setattr(type(item), "load", lambda self: Module)
    monkeypatch.setattr(execution, "load_inputs", lambda *args: {})
    with pytest.raises(RuntimeError, match="stop before"):
        execution.run_stage(item, ci_config, tmp_path, {} if jobs is None else {"jobs": jobs})
    assert held == [1 if leased else 0]
