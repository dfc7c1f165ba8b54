#!/usr/bin/env python3
"""scripts/dynamic_crossover.py: the README section it writes from `dacrt-bench --frames` JSON (per-size table with
rays per triangle, the crossover statements as the bench gave them, the machine and ISA) and how it splices it
into a README. The plot needs matplotlib and is not drawn here."""

import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "dynamic_crossover.py"


def median(kind, size, method, frame_ms, rays, mismatches=0):
    return {"kind": kind, "size": size, "method": method, "rays": rays, "rays_per_triangle": rays / 1000,
            "update_ms": 3.0, "build_ms": 1.0, "trace_ms": frame_ms - 1.0, "cold_trace_ms": frame_ms,
            "frame_ms": frame_ms, "cold_frame_ms": frame_ms + 1.0, "mismatches": mismatches}


def report():
    medians = [median("primary", 16, "ours", 2.0, 256), median("primary", 16, "embree", 5.0, 256),
               median("primary", 64, "ours", 40.0, 4096), median("primary", 64, "embree", 20.0, 4096, mismatches=2)]
    crossovers = [{"kind": "primary", "dacrt": "ours", "embree": "embree", "timing": t, "crossings": [],
                   "statement": f"DACRT faster below 1.23 rays per triangle ({t})"} for t in ("warm", "cold")]
    return {"machine": {"cpu_model": "Test CPU", "logical_cpus": 2, "isa": "auto", "isa_used": "avx2"},
            "scene": "Walker", "animation": "0 'Walk'", "fps": 24, "triangles": 1000, "threads": 2, "repeat": 3,
            "spp": 1, "frames": [{"frame": 0}, {"frame": 12}], "medians": medians, "crossovers": crossovers,
            "dacrt_disagreements": 0, "embree_mismatches": 1}


class DynamicCrossoverTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = Path(self.dir.name)
        self.json = self.path / "run.json"
        self.json.write_text(json.dumps(report()))

    def tearDown(self):
        self.dir.cleanup()

    def run_script(self, *args):
        return subprocess.run([sys.executable, str(SCRIPT), str(self.json), *args], capture_output=True, text=True)

    def test_table_names_rays_per_triangle_the_fastest_and_mismatches(self):
        out = self.run_script()
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("| 16² | 256 | 0.26 | 3.0 | **2.0** | 5.0 |", out.stdout)
        self.assertIn("| 64² | 4,096 | 4.10 | 3.0 | 40.0 | **20.0** (2 mismatches) |", out.stdout)
        self.assertIn("- warm, `ours` against `embree`: DACRT faster below 1.23 rays per triangle (warm)", out.stdout)
        self.assertIn("Test CPU", out.stdout)
        self.assertIn("DACRT kernels `avx2`", out.stdout)
        self.assertIn("1 Embree results had mismatches", out.stdout)

    def test_readme_section_is_replaced_between_the_markers_only(self):
        readme = self.path / "README.md"
        readme.write_text("before\n<!-- dynamic-crossover:begin -->\nold\n<!-- dynamic-crossover:end -->\nafter\n")
        out = self.run_script("--readme", str(readme), "--command", "dacrt-bench --frames 0-12:12")
        self.assertEqual(out.returncode, 0, out.stderr)
        text = readme.read_text()
        self.assertTrue(text.startswith("before\n<!-- dynamic-crossover:begin -->\n"))
        self.assertTrue(text.endswith("<!-- dynamic-crossover:end -->\nafter\n"))
        self.assertNotIn("\nold\n", text)
        self.assertIn("dacrt-bench --frames 0-12:12", text)

    def test_goal_counts_frames_won_at_one_ray_per_triangle_or_fewer(self):
        doc = report()

        def r(size, method, build, trace, rays):
            return {"kind": "primary", "size": size, "method": method, "build_ms": build, "trace_ms": trace,
                    "rays": rays}

        # Frame 0: ours wins at 256 rays (0.26 per triangle); frame 12: it loses. 4096 rays (> 1 per triangle)
        # do not count.
        doc["frames"] = [{"frame": 0, "results": [r(16, "ours", 0.1, 1.0, 256), r(16, "embree", 2.0, 0.1, 256),
                                                   r(64, "ours", 0.1, 9.0, 4096), r(64, "embree", 2.0, 1.0, 4096)]},
                         {"frame": 12, "results": [r(16, "ours", 0.1, 3.0, 256), r(16, "embree", 2.0, 0.1, 256)]}]
        self.json.write_text(json.dumps(doc))
        out = self.run_script()
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("- `ours` beat `embree`'s rebuild on 1 of 2 (frame, size) pairs", out.stdout)

    def test_not_a_dynamic_report_is_refused(self):
        self.json.write_text(json.dumps({"machine": {}, "results": []}))
        out = self.run_script()
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("not dacrt-bench --frames JSON", out.stderr)


if __name__ == "__main__":
    unittest.main()
