"""Pairs measured on a Dask distributed cluster (`clearance-check --scheduler
tcp://HOST:PORT`, `clearance.analyze(..., client=...)`).

The broadphase runs here; the near pairs are cut into shards of parts that
belong together (pairs sorted by their first part), each shard a task. A part's
shape travels to the cluster once (scattered, as its BREP text; instances of
one shape send it once), and on to a worker only when a shard there needs it;
each worker prepares a shape once (preparations are kept per worker process,
the most recent first, and placed per query) and measures exactly as the local
check does, so the answers are the local run's.
A shard whose worker dies is run again elsewhere by Dask; a shard that cannot
be run is reported as not done, pair by pair.
"""

import collections
import hashlib
import threading

from .options import PrepareOptions, QueryOptions
from .pairs import Item, Preparation, broadphase, failing, measure_pair

# Preparations on this worker process: shape key -> Preparation, most recently used last.
# One per shape, shared by the worker's threads: each query places the body under its lock.
_BODIES = collections.OrderedDict()
_BODIES_LOCK = threading.Lock()
_BODIES_KEPT = 256  # a prepared part is 0.2 - 5 MiB: a few hundred stay well within a worker's memory


def _preparation(key, shape, device):
    """This worker's Preparation of a shape (its body made once per process, placed per query)."""
    key = (key, device)
    with _BODIES_LOCK:
        prep = _BODIES.get(key)
        if prep is None or prep.error:  # a shape that failed once is tried again by the next run
            options = PrepareOptions(device=device).as_core()
            prep = Preparation(lambda: shape.prepare(options), twin=lambda: shape.prepare(options))
            prep.shared = True
            _BODIES[key] = prep
            while len(_BODIES) > _BODIES_KEPT:
                _BODIES.popitem(last=False)
        _BODIES.move_to_end(key)
        return prep


def measure_shard(shard, parts, request, minimum_clearance, all_distances, device):
    """Runs on a worker: [(k, result, seconds, error)] for the shard's (k, i, j)
    pairs; parts maps a part index to (shape key, shape, motion): instances of one
    shape share the key, and so one preparation."""
    items = {i: Item(str(i), str(i), None, None, motion, preparation=_preparation(key, shape, device))
             for i, (key, shape, motion) in parts.items()}
    out = []
    for k, i, j in shard:
        r, seconds, error = measure_pair(items[i], items[j], request, minimum_clearance, all_distances)
        out.append((k, r, seconds, error))
    return out


def connect(address, timeout=10):
    """A Dask client of the scheduler at address, or OSError saying why not."""
    try:
        from distributed import Client
    except ImportError as exc:
        raise OSError("--scheduler needs Dask's distributed package (Debian: python3-distributed)") from exc
    try:
        return Client(address, timeout=timeout)
    except (OSError, TimeoutError) as exc:
        raise OSError(f"cannot reach the Dask scheduler at {address}: {exc}") from exc


def check(client, parts, pairs, shapes, minimum_clearance=0.0, request=None, all_distances=False, progress=None,
          device=None, shard_size=16):
    """As clearance.pairs.check, on the cluster: shapes[i] is part i's
    clearance.Shape (unprepared; None for a part that could not be read, whose
    pairs get its error). [(result, seconds, error)] in the order of pairs."""
    from distributed import as_completed
    request = QueryOptions.of(request).without_cancel()  # a callable stays here
    out, order = broadphase(parts, pairs, minimum_clearance, all_distances)
    near = []
    for k in order:
        i, j = pairs[k]
        missing = [parts[x] for x in (i, j) if shapes[x] is None]  # a part that did not even read here
        if missing:
            out[k] = (None, 0.0, missing[0].error or f"{missing[0].label}: no shape")
        else:
            near.append((k, i, j))
    # Shards of pairs sharing parts: sorted by their first part, cut every shard_size.
    near.sort(key=lambda p: (min(p[1], p[2]), max(p[1], p[2])))
    shards = [near[n:n + shard_size] for n in range(0, len(near), shard_size)]
    # One shape travels per preparation: instances of one shape (clearance.pairs.Preparation) share it.
    needed = sorted({i for s in shards for _, a, b in s for i in (a, b)})
    first = {}
    for i in needed:
        first.setdefault(id(parts[i].preparation), i)
    groups = sorted(set(first.values()))
    scattered = dict(zip(groups, client.scatter([shapes[i] for i in groups]))) if groups else {}
    key = {i: first[id(parts[i].preparation)] for i in needed}
    # A worker keeps its preparations between runs: a shape is known there by its content, never by a
    # name that another file, or the same part changed, may carry too.
    content = {g: hashlib.sha256(shapes[g].to_brep().encode()).hexdigest() for g in groups}
    futures = {}
    for s in shards:
        own = {i: (content[key[i]], scattered[key[i]], parts[i].motion) for _, a, b in s for i in (a, b)}
        futures[client.submit(measure_shard, s, own, request, minimum_clearance, all_distances, device,
                              pure=False)] = s
    done = failed = 0
    total = len(near)
    for future in as_completed(futures):
        s = futures[future]
        try:
            rows = future.result()
        except Exception as exc:  # noqa: BLE001 - a worker lost for good, a task that raised
            rows = [(k, None, 0.0, f"not done (cluster: {exc})") for k, _, _ in s]
        for k, r, seconds, error in rows:
            out[k] = (r, seconds, error)
            failed += failing(r, minimum_clearance)
        done += len(s)
        if progress:
            progress(done, total, failed, s[-1][0])
    if progress:
        progress(total, total, failed, None)
    return out
