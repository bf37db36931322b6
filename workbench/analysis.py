"""Clearance analysis of many parts: every pair among the given objects, or the
given objects against others, results sorted by distance.

    results = clearance.analyze(doc.Objects, minimum_clearance=0.5)
    clearance.export_csv(results, "clearance.csv")     # clearance.exports
    clearance.keep_in_document(results, doc)           # clearance.make.analysis_group

What is measured: clearance.selection; each pair's result: clearance.pair_result.
"""

from . import cluster, settings
from .document import instances, is_fastener
from .objects.analysis_group import AnalysisGroup  # noqa: F401 - older documents name clearance.analysis.AnalysisGroup
from .options import QueryOptions
from .pair_result import PairResult
from .pairs import check, instance_items
from .progress import where_the_user_is


def analyze(objects, against=None, minimum_clearance=0.0, exclude=(), tolerance=None, relative_tolerance=None,
            device=None, time_limit=None, progress=None, cancel=None, all_distances=False, jobs=1, client=None,
            include_hidden=False, components=False, fasteners=(), depth=False, overlap=False):
    """Certified clearance of every pair among the parts of `objects` (or of each
    of them against each part of `against`), sorted by distance (errors last).

    objects, against: a document, its Objects, or a selection of objects; their
    parts are what clearance.document.parts finds (bodies, Part features, link
    and array elements, the solids of a merged import, placed through every
    container and link; containers are never parts, hidden objects are left out
    unless include_hidden). Parts that are one shape share one preparation.

    Pairs whose parts' boxes lie at least `minimum_clearance` apart (and apart at
    all) pass without a query: their result is a clearance.pairs.BoxResult whose
    `lower` is the boxes' gap. The others are decided at the minimum clearance
    (clearance.distance's minimum_clearance), and those that fail are measured to
    the tolerance. all_distances=True measures every pair to the tolerance instead.

    exclude: globs on part names (label paths such as 'Assembly/Bolts[2]', or
    their last label such as 'nut*'), objects (every part under them), and
    (a, b) pairs of these to skip. components=True treats each sub-assembly
    as one component: only pairs between the top-level components are checked.
    fasteners: globs (as exclude) or objects (a group of them) naming fasteners,
    and "auto" for the Fasteners workbench's objects and objects with a true
    `Fastener` property: a pair with one passes unless it interferes (a bolt's
    contact with its hole passes at any minimum clearance, its interference
    still fails).
    tolerance / relative_tolerance / device / time_limit (seconds per pair): as
    clearance.distance, defaulting to the preferences. progress(done, total, label)
    is called before each measured pair; cancel() returning True stops the analysis
    (the pairs not measured are reported with the error "not done"). progress=True
    shows it where the user is (clearance.progress): the analysis panel running
    it (whose Cancel then stops it), else FreeCAD's status bar, else the console. jobs > 1 measures that many
    pairs at once (threads; same results, same order); progress and cancel are then
    called from this thread as pairs finish. client: a Dask distributed Client;
    the pairs are then measured on its cluster (clearance.cluster), with the same
    answers, and cancel is not polled. depth=True: each interfering pair's result
    also has its certified depth, overlap=True its common volume (clearance.distance's
    depth and overlap)."""
    # The compiled library, imported here rather than with this module: documents that
    # name clearance.analysis.AnalysisGroup (above) open without it.
    from . import api  # noqa: F401 - first: without it the analysis stops here, before any walk
    if progress is True:
        progress, shown_cancel = where_the_user_is()
        cancel = cancel or shown_cancel
    todo = _pairs_to_measure(objects, against, exclude, components, include_hidden)
    device = device if device is not None else settings.device()
    # With jobs > 1 the queries run on other threads: cancel (which may touch the GUI) is polled here, between pairs.
    request = _query_options(tolerance, relative_tolerance, time_limit, cancel if jobs <= 1 else None, depth, overlap)
    items, pairs = _items(todo, device, request.memory_budget_mb)
    outcome = _measure(items, pairs, minimum_clearance, request, all_distances, _reporter(progress, todo), cancel,
                       jobs, client, device)
    return _results(todo, outcome, minimum_clearance, fasteners)


def _pairs_to_measure(objects, against, exclude, components, include_hidden):
    """The (a, b) part pairs of the analysis (clearance.selection), exclusions and components applied."""
    from .selection import pairs_to_check, parts
    found = parts(objects, include_hidden)
    others = parts(against, include_hidden) if against is not None else None
    return pairs_to_check(found, others, exclude, components)


def _query_options(tolerance, relative_tolerance, time_limit, cancel, depth=False, overlap=False):
    """Each pair's QueryOptions: the arguments given, the preferences for those left at None."""
    rel = relative_tolerance if relative_tolerance is not None else settings.relative_tolerance()
    time_limit = time_limit if time_limit is not None else settings.time_limit()
    return QueryOptions(tolerance=tolerance, relative_tolerance=rel, time_limit=time_limit, cancel=cancel,
                        memory_budget_mb=settings.memory_budget_mb() or None, depth=depth, overlap=overlap)


def _items(todo, device, budget):
    """(items, pairs): one clearance.pairs.Item per part the pairs use (parts that are
    one shape share one preparation), and the pairs as indices into them."""
    from . import api
    from .shapes import placement_motion
    index, used = {}, []
    for part in [p for pair in todo for p in pair]:
        if part.where not in index:
            index[part.where] = len(used)
            used.append(part)

    def prepare(f, shape, twin):
        # Through the prepared-body cache: a second analysis of unchanged parts prepares nothing.
        return api.prepared(used[f].shape, device, ("analysis", used[f].where, twin), budget)

    items = instance_items([(p.name, placement_motion(p.placement)) for p in used], instances(used),
                           lambda f: api.read(used[f].shape), prepare)
    return items, [(index[a.where], index[b.where]) for a, b in todo]


def _reporter(progress, todo):
    """The progress(done, total, failed, k) clearance.pairs.check calls, as analyze's
    progress(done, total, label) takes it."""
    def report(done, total, failed, k):
        if progress:
            progress(done, total, f"{todo[k][0].name} - {todo[k][1].name}" if k is not None else "")
    return report


def _measure(items, pairs, minimum_clearance, request, all_distances, report, cancel, jobs, client, device):
    """[(result, seconds, error)] of the pairs: here (jobs threads), or on a Dask cluster's client."""
    if client is not None:
        return cluster.check(client, items, pairs, [it.shape for it in items], minimum_clearance, request,
                             all_distances, progress=report, device=device)
    return check(items, pairs, minimum_clearance, request, all_distances, progress=report, cancel=cancel, jobs=jobs)


def _results(todo, outcome, minimum_clearance, fasteners):
    """The PairResults of the measured pairs, sorted by distance (errors last)."""
    # Once per part, not per pair: with "auto" each test walks the part's chain.
    fastener = {}
    for part in (p for pair in todo for p in pair):
        if part.where not in fastener:
            fastener[part.where] = is_fastener(part, fasteners)
    results = [PairResult(a, b, r, minimum_clearance, seconds, error, fastener=fastener[a.where] or fastener[b.where])
               for (a, b), (r, seconds, error) in zip(todo, outcome)]
    results.sort(key=PairResult.sort_key)
    return results
