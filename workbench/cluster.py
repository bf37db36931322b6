"""Pairs measured on a Dask distributed cluster (`clearance-check --scheduler
tcp://HOST:PORT`, `clearance.analyze(..., client=...)`).

The broadphase runs here; the near pairs are cut into shards of parts that
belong together (pairs sorted by their first part), each shard a task. A part's
shape travels to the cluster once (scattered, as its BREP text), and on to a
worker only when a shard there needs it; each worker prepares a part once
(prepared bodies are kept per worker process, the most recent first) and
measures exactly as the local check does, so the answers are the local run's.
A shard whose worker dies is run again elsewhere by Dask; a shard that cannot
be run is reported as not done, pair by pair.
"""

import collections
import threading

from .pairs import broadphase, failing

# Prepared bodies on this worker process: part key -> body, most recently used last.
_BODIES = collections.OrderedDict()
_BODIES_LOCK = threading.Lock()
_BODIES_KEPT = 256  # a prepared part is 0.2 - 5 MiB: a few hundred stay well within a worker's memory


def _body(key, shape, motion, device):
    """The prepared, placed body of a part on this worker (prepared once per process)."""
    from .shapes import placement_motion
    with _BODIES_LOCK:
        body = _BODIES.get(key)
        if body is not None:
            _BODIES.move_to_end(key)
            return body
    body = shape.prepare({"device": device})
    body.set_placement(placement_motion(motion))
    with _BODIES_LOCK:
        _BODIES[key] = body
        while len(_BODIES) > _BODIES_KEPT:
            _BODIES.popitem(last=False)
    return body


def measure_shard(shard, parts, request, minimum_clearance, all_distances, device):
    """Runs on a worker: [(k, result, seconds, error)] for the shard's (k, i, j)
    pairs; parts maps a part index to (key, shape, motion)."""
    from .pairs import Item, measure_pair
    items = {}
    for i, (key, shape, motion) in parts.items():
        items[i] = Item(key, key, None, (lambda k, s, m: lambda: _body(k, s, m, device))(key, shape, motion), motion)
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
    request = {k: v for k, v in dict(request or {}).items() if k != "cancel"}  # a callable stays here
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
    needed = sorted({i for s in shards for _, a, b in s for i in (a, b)})
    scattered = dict(zip(needed, client.scatter([shapes[i] for i in needed]))) if needed else {}
    futures = {}
    for s in shards:
        own = {i: (f"{parts[i].name}#{i}", scattered[i], parts[i].motion) for _, a, b in s for i in (a, b)}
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
