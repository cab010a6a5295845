"""Sweeps of a scenario over a grid of --set values, on local processes or a
Dask cluster (dask.distributed), in chunks of variants per task."""
import itertools as _itertools
import json as _json
import os as _os

from . import _core


def _variants(vary):
    if not isinstance(vary, dict) or not vary:
        from . import InputError
        raise InputError("vary: expected a non-empty dict of {'path.to.key': [values, ...]}")
    keys = list(vary)
    for k in keys:
        if isinstance(vary[k], (str, bytes)) or not hasattr(vary[k], "__iter__"):
            from . import InputError
            raise InputError("vary.%s: expected a list of values" % k)
    # The cartesian product, first key slowest: the order of `lksim sweep`.
    return keys, [dict(zip(keys, combo)) for combo in _itertools.product(*[list(vary[k]) for k in keys])]


def _run_chunk(scenario, base_sets, chunk):
    """Runs a list of variants; returns their summaries (dicts), in order."""
    from . import set_strings
    out = []
    for variant in chunk:
        out.append(_json.loads(_core.run_summary(scenario, base_sets + set_strings(variant))))
    return out


def _chunks(items, size):
    return [items[i:i + size] for i in range(0, len(items), size)]


def sweep(scenario, vary, set=None, client=None, chunk_size=None, workers=None):
    """Runs `scenario` once per combination of the `vary` values.

    vary: {"vehicle.speed_kmh": [10, 20, 30], "road.friction": [0.5, 0.9]}.
    Returns one dict per variant, in the order of the product (first key
    slowest, as `lksim sweep`): the varied values, then the summary's keys.

    client=None runs on local processes (`workers` of them, default all
    cores). With a dask.distributed.Client the variants go to that cluster's
    workers, `chunk_size` variants per task (default: about four tasks per
    worker), so a million variants are not a million tasks. The scenario must
    be a shipped name or a path every worker can read.
    """
    from . import set_strings
    scenario = str(scenario)
    base_sets = set_strings(set)
    keys, variants = _variants(vary)
    # Bad input fails here, before anything is sent anywhere (every variant
    # of a grid up to 1000, as lksim sweep; the first of a larger one).
    for variant in variants[:1000]:
        _core.Simulation(scenario, base_sets + set_strings(variant))
    if client is None:
        n = workers or _os.cpu_count() or 1
        size = chunk_size or max(1, -(-len(variants) // (4 * n)))
        chunks = _chunks(variants, size)
        if n == 1 or len(chunks) == 1:
            results = [_run_chunk(scenario, base_sets, c) for c in chunks]
        else:
            import concurrent.futures as cf
            import multiprocessing as mp
            with cf.ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn")) as pool:
                results = list(pool.map(_run_chunk, [scenario] * len(chunks), [base_sets] * len(chunks), chunks))
    else:
        n = max(1, len(client.scheduler_info().get("workers", {})))
        size = chunk_size or max(1, -(-len(variants) // (4 * n)))
        chunks = _chunks(variants, size)
        futures = client.map(_run_chunk, [scenario] * len(chunks), [base_sets] * len(chunks), chunks, pure=False)
        results = client.gather(futures)
    rows = []
    for variant, summary in zip(variants, (s for chunk in results for s in chunk)):
        row = dict(variant)
        row.update(summary)
        rows.append(row)
    return rows
