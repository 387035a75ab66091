"""Faults of a Dask run at the evaluator (hullblend/optimise/parallel.py ``DaskEvaluator``, cluster.py).

- chunks: a generation's genomes go out in a few tasks, largest first, covering every genome in order;
  the records equal the in-process evaluations;
- a candidate that kills its worker every time (Dask's ``KilledWorker``) is recorded as invalid with one
  warning line naming it and the worker, and the other genomes of its chunk are evaluated;
- the scheduler gone mid-generation: one-line :class:`HullInputError` (exit 2 in the CLI), nothing lost;
- a worker that joins after the start check with other hullblend code evaluates nothing: it is named
  in one warning line and retired, and its chunk goes to the other worker.
"""

from __future__ import annotations

import logging
import threading

import pytest
import synthetic

from hullblend.errors import HullInputError
from hullblend.optimise import cluster as hc
from hullblend.optimise import load_study
from hullblend.optimise.parallel import DaskEvaluator
from hullblend.optimise.pipeline import evaluate
from hullblend.optimise.runner import code_fingerprint
from hullblend.optimise.study import genome_key

GENOMES = [[0.1, 0.2], [0.3, 0.6], [0.92, 0.1], [0.4, 0.4], [0.5, 0.7], [0.2, 0.9], [0.6, 0.3], [0.7, 0.8]]


@pytest.mark.parametrize("n, slots, per", [(0, 2, 2), (1, 2, 2), (5, 2, 1), (48, 2, 2), (48, 8, 2), (7, 1, 3)])
def test_chunk_bounds_cover_in_order_and_shrink(n, slots, per):
    b = hc.chunk_bounds(n, slots, per)
    assert [i for lo, hi in b for i in range(lo, hi)] == list(range(n))
    sizes = [hi - lo for lo, hi in b]
    assert sizes == sorted(sizes, reverse=True) and all(s >= 1 for s in sizes)
    if n:
        assert sizes[0] == -(-n // (per * slots)) and sizes[-1] == 1
    assert hc.chunk_bounds(48, 2, 2) == [(0, 12), (12, 21), (21, 28), (28, 33), (33, 37), (37, 40), (40, 42),
                                         (42, 44), (44, 45), (45, 46), (46, 47), (47, 48)]


def _study(write_study, tmp_path, objective: str = "standin_quadratic"):
    path = write_study()
    text = path.read_text()
    if objective == "killer_quadratic":
        text = text.replace('plugins = ["synthetic"]', 'plugins = ["synthetic", "cluster_faults"]')
    path.write_text(text.replace('kind = "standin_quadratic"', f'kind = "{objective}"'))
    return load_study(path)


def _local(distributed, **kw):
    return distributed.LocalCluster(threads_per_worker=1, protocol="tcp://", host="127.0.0.1",
                                    dashboard_address=":0", **kw)


def test_chunked_records_equal_the_in_process_ones(write_study, tmp_path):
    distributed = pytest.importorskip("distributed")
    st = _study(write_study, tmp_path)
    with _local(distributed, n_workers=2, processes=False) as lc, distributed.Client(lc) as client:
        ev = DaskEvaluator(client=client, chunks_per_worker=1)
        ev.prepare(st, code_fingerprint)
        recs = list(ev.imap(st, GENOMES))
    assert sorted(r["key"] for r in recs) == sorted(genome_key(g) for g in GENOMES)
    ref = {genome_key(g): evaluate(st, g) for g in GENOMES}
    for r in recs:
        assert (r["ok"], r["failure"], r["objectives"]) == (ref[r["key"]]["ok"], ref[r["key"]]["failure"],
                                                           ref[r["key"]]["objectives"])


@pytest.mark.slow
def test_killed_worker_candidate_is_invalid_the_others_evaluated(write_study, tmp_path, caplog):
    distributed = pytest.importorskip("distributed")
    import dask

    st = _study(write_study, tmp_path, "killer_quadratic")
    genomes = GENOMES[:5]  # the third kills its worker: [0.92, 0.1]
    killer = genome_key(genomes[2])
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), \
            _local(distributed, n_workers=2, processes=True) as lc, distributed.Client(lc) as client:
        ev = DaskEvaluator(client=client, chunks_per_worker=1)  # chunks of 3, 1, 1: the killer in the first
        ev.prepare(st, code_fingerprint)
        with caplog.at_level(logging.WARNING, logger="hullblend"):
            recs = {r["key"]: r for r in ev.imap(st, genomes)}
    assert sorted(recs) == sorted(genome_key(g) for g in genomes)
    bad = recs.pop(killer)
    assert not bad["ok"] and "KilledWorker" in bad["failure"] and "tcp://127.0.0.1:" in bad["failure"]
    assert all(r["ok"] for r in recs.values()), [r["failure"] for r in recs.values()]
    assert list(recs[genome_key(genomes[0])]["objectives"].values()) == list(evaluate(
        _study(write_study, tmp_path), genomes[0])["objectives"].values())  # the stand-in's value
    lines = [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING and r.name.startswith("hullblend")]
    assert len(lines) == 1 and killer in lines[0] and "invalid" in lines[0] and "\n" not in lines[0], lines


def test_scheduler_gone_mid_generation_is_one_line(write_study, tmp_path, monkeypatch):
    distributed = pytest.importorskip("distributed")
    monkeypatch.setitem(synthetic.SLEEP, "seconds", 0.3)
    st = _study(write_study, tmp_path)
    lc = _local(distributed, n_workers=1, processes=False)
    client = distributed.Client(lc)
    try:
        ev = DaskEvaluator(client=client, chunks_per_worker=len(GENOMES), timeout=5)  # one genome per task
        got = []
        with pytest.raises(HullInputError) as err:
            for rec in ev.imap(st, GENOMES):
                got.append(rec)
                if len(got) == 1:
                    threading.Thread(target=lc.close).start()
        msg = str(err.value)
        assert "the Dask scheduler is gone" in msg and "--resume" in msg and "\n" not in msg
        assert 1 <= len(got) < len(GENOMES)
    finally:
        client.close()
        lc.close()


def test_late_worker_with_other_code_is_refused_by_name(write_study, tmp_path, monkeypatch, caplog):
    distributed = pytest.importorskip("distributed")
    monkeypatch.setitem(synthetic.SLEEP, "seconds", 0.1)
    st = _study(write_study, tmp_path)
    with _local(distributed, n_workers=1, processes=False) as lc, distributed.Client(lc) as client:
        ev = DaskEvaluator(client=client, chunks_per_worker=2)
        ev.prepare(st, code_fingerprint)  # one worker, checked at the start
        first = set(client.scheduler_info(n_workers=-1)["workers"])
        lc.scale(2)
        client.wait_for_workers(2, timeout=60)
        late = (set(client.scheduler_info(n_workers=-1)["workers"]) - first).pop()
        real = hc.worker_identity

        def patched(fingerprint):  # the late worker runs other code
            me = real(fingerprint)
            return dict(me, code="0" * 64) if distributed.get_worker().address == late else me

        monkeypatch.setattr(hc, "worker_identity", patched)
        with caplog.at_level(logging.WARNING, logger="hullblend"):
            recs = list(ev.imap(st, GENOMES))
        workers_after = set(client.scheduler_info(n_workers=-1)["workers"])
    assert sorted(r["key"] for r in recs) == sorted(genome_key(g) for g in GENOMES)
    assert ev.refused == {late} and late not in workers_after
    lines = [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING and r.name.startswith("hullblend")]
    assert len(lines) == 1 and f"worker {late} runs hullblend" in lines[0] and "refused" in lines[0], lines
    assert "\n" not in lines[0]


def test_tune_allocator_once_and_not_over_the_users_setting(monkeypatch):
    monkeypatch.setattr(hc, "_TUNED", [])
    monkeypatch.setenv("MALLOC_MMAP_THRESHOLD_", "131072")  # the user's choice is kept
    assert hc.tune_allocator() is False and hc._TUNED == [False]
    monkeypatch.setattr(hc, "_TUNED", [])
    monkeypatch.delenv("MALLOC_MMAP_THRESHOLD_")
    import platform

    expected = platform.system() == "Linux" and platform.libc_ver()[0] == "glibc"
    assert hc.tune_allocator() is expected
    monkeypatch.setenv("MALLOC_MMAP_THRESHOLD_", "131072")
    assert hc.tune_allocator() is expected  # once per process: the first answer stands
