"""The typed values of an analysis (clearance.options): Exclusion parses from
and formats to the analysis group's stored strings and compares unordered; Kept
takes its words; the options dataclasses give the core and the queries what the
dicts they replace gave."""

import pickle
import unittest

import clearance
from clearance.options import (Exclusion, Kept, PrepareOptions, QueryOptions, format_exclusion, split_exclusions)


class Named:
    """Stands in for a document object: exclusions know it by its Name."""

    def __init__(self, name):
        self.Name = name


class ExclusionTest(unittest.TestCase):
    def test_stored_form(self):
        self.assertEqual(Exclusion.parse("Block|Rod"), Exclusion("Block", "Rod"))
        self.assertEqual(Exclusion.parse("Cap"), "Cap")  # a single: its name, as analyze takes it
        self.assertEqual(Exclusion.parse("A|B|C"), Exclusion("A", "B|C"))  # split once, as before
        self.assertEqual(Exclusion("Block", "Rod").format(), "Block|Rod")
        self.assertEqual(str(Exclusion(Named("Block"), "Rod")), "Block|Rod")
        for text in ("Block|Rod", "Cap", "Assembly/Bolts[2]|nut*"):
            parsed = Exclusion.parse(text)
            self.assertEqual(format_exclusion(parsed), text)

    def test_unordered(self):
        self.assertEqual(Exclusion("A", "B"), Exclusion("B", "A"))
        self.assertEqual(hash(Exclusion("A", "B")), hash(Exclusion("B", "A")))
        self.assertEqual(Exclusion(Named("A"), "B"), Exclusion("B", "A"))
        self.assertNotEqual(Exclusion("A", "B"), Exclusion("A", "C"))
        self.assertEqual(len({Exclusion("A", "B"), Exclusion("B", "A")}), 1)

    def test_from_what_analyze_takes(self):
        cap = Named("Cap")
        singles, pairs = split_exclusions(["nut*", cap, ("Block", "Plate"), ["Rod", "Pin"], Exclusion("X", "Y"),
                                           ("a", "b", "c")])
        self.assertEqual(singles, ["nut*", cap, ("a", "b", "c")])
        self.assertEqual(pairs, [Exclusion("Block", "Plate"), Exclusion("Pin", "Rod"), Exclusion("X", "Y")])
        x, y = Exclusion("Block", "Plate")
        self.assertEqual((x, y), ("Block", "Plate"))
        self.assertEqual(Exclusion("Block", "Plate").as_tuple(), ("Block", "Plate"))
        self.assertEqual(split_exclusions(None), ([], []))

    def test_package_names_it(self):
        self.assertIs(clearance.Exclusion, Exclusion)
        self.assertIs(clearance.Kept, Kept)


class KeptTest(unittest.TestCase):
    def test_words(self):
        for word in ("measured", "failing", "none"):
            self.assertIs(Kept(word), Kept[word])
            self.assertEqual(Kept[word], word)
            self.assertEqual(f"{Kept[word]}", word)
        with self.assertRaises(ValueError):
            Kept("some")

    def test_keeps(self):
        class Pair:
            def __init__(self, passes):
                self.passes = passes
        passing, failing = Pair(True), Pair(False)
        self.assertEqual([Kept.measured.keeps(passing), Kept.measured.keeps(failing)], [True, True])
        self.assertEqual([Kept.failing.keeps(passing), Kept.failing.keeps(failing)], [False, True])
        self.assertEqual([Kept.none.keeps(passing), Kept.none.keeps(failing)], [False, False])


class OptionsTest(unittest.TestCase):
    def test_prepare_options_as_the_core_takes_them(self):
        self.assertEqual(PrepareOptions().as_core(), {"device": None, "deviation_target": None, "memory_budget_mb": None})
        self.assertEqual(PrepareOptions(device="cpu", memory_budget_mb=64).as_core(),
                         {"device": "cpu", "deviation_target": None, "memory_budget_mb": 64})

    def test_query_options(self):
        stop = lambda: False  # noqa: E731
        q = QueryOptions.of({"tolerance": 1e-3, "time_limit": 2.0, "cancel": stop})
        self.assertIs(QueryOptions.of(q), q)
        self.assertEqual(QueryOptions.of(None), QueryOptions())
        self.assertEqual(q.as_kwargs(), {"tolerance": 1e-3, "relative_tolerance": None, "time_limit": 2.0,
                                         "memory_budget_mb": None, "cancel": stop, "depth": False, "overlap": False})
        travelling = q.without_cancel()
        self.assertIsNone(travelling.cancel)
        self.assertEqual(pickle.loads(pickle.dumps(travelling)), travelling)  # to a cluster's workers
        with self.assertRaises(TypeError):
            QueryOptions.of({"tolerence": 1e-3})  # a misspelt keyword is an error, not ignored


if __name__ == "__main__":
    unittest.main()
