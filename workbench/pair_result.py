"""PairResult: one analysed pair of clearance.analyze, as the table, the
reports and keep_in_document take it."""

from .pairs import INF, BoxResult, distance_shown, pair_row


class PairResult:
    """One analysed pair: object1, object2 (clearance.document.DocumentPart:
    `.name` its label path), the clearance.Result (a clearance.pairs.BoxResult
    when the parts' boxes alone show that it passes; None on an error, with the
    message in `error`), whether it passes the minimum clearance, and the
    seconds it took. `fastener`: one of the parts is a fastener (it passes
    unless it interferes)."""

    def __init__(self, object1, object2, result, minimum_clearance, seconds, error="", fastener=False):
        self.object1, self.object2, self.result, self.error, self.seconds = object1, object2, result, error, seconds
        self.minimum_clearance, self.fastener = minimum_clearance, fastener
        self.row = pair_row(object1.name, object2.name, result, minimum_clearance, seconds, error, fastener)
        self.status = self.row["status"]
        self.passes, self.verdict, self.at_limit = self.row["passes"], self.row["verdict"], self.row["at_limit"]

    @property
    def distance(self):
        """The measured distance (the certified upper bound of an interval that met
        the tolerance); None for a pair only decided (see `lower`), infinite when
        only the boxes were looked at."""
        if not self.result:
            return INF
        return self.row["distance"] if self.measured else INF

    @property
    def lower(self):
        return self.row["lower"]

    @property
    def measured(self):
        """Whether the pair was measured (not passed on its parts' boxes alone)."""
        return self.result is not None and not isinstance(self.result, BoxResult)

    @property
    def label(self):
        return f"{self.object1.name} - {self.object2.name}"

    def sort_key(self):
        """Errors last; measured pairs by their certified lower bound, then box-passed pairs by their boxes' gap."""
        return (self.result is None, not self.measured, self.result.lower if self.result else 0.0)

    def as_dict(self):
        """The pair as the reports take it (clearance.pairs.pair_row), with the parts' names."""
        row = dict(self.row)
        row.update(object1=self.object1.name, object2=self.object2.name)
        return row

    def __repr__(self):
        if not self.result:
            return f"<clearance.PairResult {self.label}: error: {self.error}>"
        if not self.measured:
            return f"<clearance.PairResult {self.label}: clear, boxes {self.result.lower:.6g} apart>"
        shown = distance_shown(self.row)
        return (f"<clearance.PairResult {self.label}: {self.status} {shown} "
                f"[{self.result.lower:.6g}, {self.result.upper:.6g}]{'' if self.passes else ' FAIL'}"
                f"{' (at the limit)' if self.at_limit else ''}>")
