"""Pairs on a Dask distributed cluster: a scheduler and two worker processes on
loopback, started and stopped here (each worker one thread, 1 GB at most). The
answers of `clearance-check --scheduler` and `analyze(client=...)` equal the
local run's; a worker lost before the run loses nothing; an unreachable
scheduler is a clear error."""

import importlib.util
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import FreeCAD
import Part

import clearance
from documents import link_array

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON = sys.executable if os.path.basename(sys.executable).startswith("python") else "/usr/bin/python3"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start(*command):
    return subprocess.Popen(list(command), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)


@unittest.skipUnless(shutil.which("dask-scheduler") and importlib.util.find_spec("distributed"),
                     "Dask's distributed package is not installed (python3-distributed)")
class ClusterTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        from distributed import Client
        cls.address = f"tcp://127.0.0.1:{free_port()}"
        cls.processes = [start("dask-scheduler", "--host", "127.0.0.1", "--port", cls.address.rsplit(":", 1)[1],
                               "--no-dashboard")]
        for _ in range(2):
            cls.processes.append(start("dask-worker", cls.address, "--nworkers", "1", "--nthreads", "1",
                                       "--memory-limit", "1GB", "--no-dashboard", "--death-timeout", "60"))
        cls.client = Client(cls.address, timeout=60)
        cls.client.wait_for_workers(2, timeout=60)
        cls.tmp = tempfile.mkdtemp()
        V = FreeCAD.Vector
        holes = [(5, 5, 2.5), (15, 5, 2.0), (10, 14, 3.0)]
        plate = Part.makeBox(20, 20, 4)
        for x, y, r in holes:
            plate = plate.cut(Part.makeCylinder(r, 4, V(x, y, 0)))
        plate.exportStep(os.path.join(cls.tmp, "plate.step"))
        for n, (x, y, r) in enumerate(holes):
            Part.makeCylinder(r - 0.1 * (n + 1), 8, V(x, y, -2)).exportBrep(os.path.join(cls.tmp, f"pin{n}.brep"))
        Part.makeBox(5, 5, 5, V(20.5, 0, 0)).exportBrep(os.path.join(cls.tmp, "block.brep"))
        Part.makeSphere(2, V(10, 10, 6.2)).exportBrep(os.path.join(cls.tmp, "ball.brep"))
        Part.makeSphere(2, V(60, 10, 0)).exportBrep(os.path.join(cls.tmp, "far.brep"))

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        for p in cls.processes:
            p.terminate()
        for p in cls.processes:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def run_check(self, *args):
        p = subprocess.run([PYTHON, "-m", "clearance.cli", self.tmp, "--json", *args], capture_output=True, text=True,
                           timeout=600)
        return p.returncode, p.stdout, p.stderr

    @staticmethod
    def answers(out):
        data = json.loads(out)
        return data["failed"], data["passed_on_boxes"], {
            (p["a"], p["b"]): (p["status"], p["lower"], p["upper"], p["element1"], p["element2"], p["point1"],
                               p["point2"], p["measured"]) for p in data["pairs"]}

    def assertSameAnswers(self, remote, local):
        """The verdicts and elements exactly, the bounds to 1e-12, the witnesses to 1e-6 of the parts: a
        worker gets its parts through a BREP round trip, which may move their geometry in the last bits,
        and a witness on a continuum of closest points (a pin in its hole) may then slide along it."""
        (fr, pr, rr), (fl, pl, rl) = self.answers(remote), self.answers(local)
        self.assertEqual((fr, pr, rr.keys()), (fl, pl, rl.keys()))
        for key, r in rr.items():
            l = rl[key]
            self.assertEqual((r[0], r[3], r[4], r[7]), (l[0], l[3], l[4], l[7]), key)
            for k in (1, 2):
                self.assertAlmostEqual(r[k], l[k], delta=1e-12 * (1 + abs(l[k])), msg=key)
            for k in (5, 6):
                self.assertLess(max(abs(a - b) for a, b in zip(r[k], l[k])), 1e-6 * 30, key)  # the parts span 30 mm

    def test_check_on_the_cluster_equals_the_local_run(self):
        for args in (("--min-clearance", "0.5"), ("--min-clearance", "0.5", "--all-distances")):
            code, local, err = self.run_check(*args)
            self.assertEqual(code, 1, err)
            code, remote, err = self.run_check(*args, "--scheduler", self.address)
            self.assertEqual(code, 1, err)
            self.assertSameAnswers(remote, local)
            self.assertGreaterEqual(len(self.answers(local)[2]), 6)

    def test_analysis_on_the_cluster_equals_the_local_run(self):
        spec = importlib.util.spec_from_file_location("make_demo_assembly", os.path.join(HERE, "..", "..", "tools",
                                                                                         "make_demo_assembly.py"))
        demo = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(demo)
        path = os.path.join(self.tmp, "demo.FCStd")
        demo.main(path)
        doc = FreeCAD.openDocument(path)
        try:
            def table(results):
                return [(p.object1.Name, p.object2.Name, p.status, p.result.lower if p.result else None,
                         p.result.upper if p.result else None, p.passes) for p in results]
            local = clearance.analyze(doc.Objects, minimum_clearance=1.0, time_limit=0)
            remote = clearance.analyze(doc.Objects, minimum_clearance=1.0, time_limit=0, client=self.client)
            self.assertEqual(table(remote), table(local))
            self.assertEqual(sum(not p.passes for p in remote), 3)
        finally:
            FreeCAD.closeDocument(doc.Name)

    def test_instances_on_the_cluster_equal_the_local_run(self):
        """A link array (instances of one shape, one preparation per worker, placed per
        query) and an App::Part of copies: the cluster's answers are the local run's."""
        V = FreeCAD.Vector
        doc = FreeCAD.newDocument("ClusterInstances")
        try:
            src = doc.addObject("Part::Cylinder", "Pin")
            src.Radius, src.Height = 2, 10
            src.Visibility = False
            doc.recompute()
            link_array(doc, "Pins", src, [V(4.7 * k - (0.6 if k == 5 else 0), 0, 0) for k in range(6)])

            def table(results):
                return [(p.object1.name, p.object2.name, p.status, p.result.lower if p.result else None,
                         p.result.upper if p.result else None, p.passes) for p in results]
            local = clearance.analyze(doc, minimum_clearance=0.6, time_limit=0)
            remote = clearance.analyze(doc, minimum_clearance=0.6, time_limit=0, client=self.client)
            self.assertEqual(table(remote), table(local))
            self.assertEqual({p.label for p in local if not p.passes}, {"Pins[4] - Pins[5]"})
            # The pin grows: the workers keep preparations between runs, and must not measure the old pin.
            src.Radius = 2.4
            doc.recompute()
            local = clearance.analyze(doc, minimum_clearance=0.6, time_limit=0)
            remote = clearance.analyze(doc, minimum_clearance=0.6, time_limit=0, client=self.client)
            self.assertEqual(table(remote), table(local))
            self.assertEqual([p.status for p in local if p.label == "Pins[4] - Pins[5]"], ["interference"])
        finally:
            FreeCAD.closeDocument(doc.Name)

    def test_unreachable_scheduler(self):
        code, _, err = self.run_check("--scheduler", f"tcp://127.0.0.1:{free_port()}")
        self.assertEqual(code, 2)
        self.assertIn("cannot reach the Dask scheduler", err)

    def test_zz_a_lost_worker_loses_nothing(self):  # last: it stops a worker
        code, local, _ = self.run_check("--min-clearance", "0.5")
        self.processes[-1].terminate()
        self.processes[-1].wait(timeout=30)
        deadline = time.time() + 30
        while len(self.client.scheduler_info()["workers"]) > 1 and time.time() < deadline:
            time.sleep(0.2)
        code, remote, err = self.run_check("--min-clearance", "0.5", "--scheduler", self.address)
        self.assertEqual(code, 1, err)
        self.assertSameAnswers(remote, local)


if __name__ == "__main__":
    unittest.main()
