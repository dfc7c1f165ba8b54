#!/usr/bin/env python3
"""scripts/seed_table.py: the tables it writes from dacrt-bench JSON (speed-ups, medians, cold and setup shares,
the ablation relative to each variant's base) and how it splices them into a README. The chart needs matplotlib
and is not drawn here."""

import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "seed_table.py"


def result(scene, kind, size, method, ms, **extra):
    r = {"scene": scene, "kind": kind, "size": size, "method": method, "triangles": 1000, "rays": size * size * 4,
         "threads": 1, "trace_ms": ms, "cold_ms": 2 * ms, "warm_setup_ms": 0.05 * ms, "cold_setup_ms": 0.2 * ms,
         "ray_box_tests": 100, "ray_triangle_tests": 50, "ray_swaps": 10, "build_ms": 1.0, "bytes_per_ray": 60.0}
    r.update(extra)
    return r


def bench(results):
    return {"machine": {"cpu_model": "Test CPU", "logical_cpus": 2, "isa": "auto", "isa_used": "avx2",
                        "cpu_has_avx2": True, "cpu_has_avx512f": False}, "results": results}


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True)


class SeedTableTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = Path(self.dir.name)

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, doc):
        p = self.path / name
        p.write_text(json.dumps(doc))
        return str(p)

    def test_speedups_and_medians(self):
        main = self.write("main.json", bench([
            result("hall", "primary", 512, "afra", 100.0), result("hall", "primary", 512, "ours", 80.0),
            result("hall", "primary", 1024, "afra", 400.0), result("hall", "primary", 1024, "ours", 250.0),
            result("hall", "diffuse", 1024, "afra", 300.0), result("hall", "diffuse", 1024, "ours", 200.0,
                                                                      ray_box_tests=50),
        ]))
        out = run(main)
        self.assertEqual(out.returncode, 0, out.stderr)
        text = out.stdout
        self.assertIn("Test CPU (2 logical CPUs; AVX2, no AVX-512), DACRT kernels `avx2`", text)
        self.assertIn("| hall | 1,000 | primary | 100 / 80.0 (**1.25**) | 400 / 250 (**1.60**) |", text)
        self.assertIn("| hall | 1,000 | diffuse | – | 300 / 200 (**1.50**) |", text)
        # 1024: speed-ups 1.60 and 1.50, median 1.55.
        self.assertIn("1024²: median ours/afra **1.55**, min 1.50, max 1.60 over 2 rows", text)
        # Detail at the largest size: cold ratio, setup shares (5 % warm, 10 % cold), box tests 50 %.
        # ... and the counters priced (box 1.15, swap 12.6, triangle 3.4 ns): afra 411 against ours 353.5 ns.
        self.assertIn("| hall | diffuse | 4,194,304 | 600 / 400 (1.50) | 5.0 / 10.0 | 50.0 % | 100.0 % | 100.0 % "
                      "| 1.16 |", text)
        # The priced speed-ups: 1.00 (equal counts) and 1.16 at 1024, median 1.08.
        self.assertIn("1024²: priced median ours/afra **1.08**, min 1.00 (hall primary), max 1.16, 0 of 2 rows below "
                      "1.00", text)

    def test_ablation_is_relative_to_each_variants_base(self):
        main = self.write("main.json", bench([result("bunny", "primary", 1024, "afra", 200.0),
                                              result("bunny", "primary", 1024, "ours", 100.0)]))
        ablation = self.write("ablation.json", bench([
            result("bunny", "primary", 1024, "afra", 200.0), result("bunny", "primary", 1024, "ours", 100.0),
            result("bunny", "primary", 1024, "ours-no-skip", 150.0),
            result("bunny", "primary", 1024, "afra-paper", 260.0)]))
        out = run(main, "--ablation", ablation)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("| bunny | primary | 200 | 100 (2.00) | 150 (1.50) | 260 (1.30) |", out.stdout)

    def test_splices_between_the_markers_and_keeps_the_rest(self):
        main = self.write("main.json", bench([result("hall", "primary", 512, "afra", 100.0),
                                              result("hall", "primary", 512, "ours", 50.0)]))
        readme = self.path / "README.md"
        readme.write_text("# Title\nbefore\n<!-- seed-table:begin -->\nold table\n<!-- seed-table:end -->\nafter\n")
        out = run(main, "--readme", str(readme))
        self.assertEqual(out.returncode, 0, out.stderr)
        content = readme.read_text()
        self.assertTrue(content.startswith("# Title\nbefore\n<!-- seed-table:begin -->\n"))
        self.assertTrue(content.endswith("<!-- seed-table:end -->\nafter\n"))
        self.assertNotIn("old table", content)
        self.assertIn("(**2.00**)", content)
        # Again: the block is replaced, not appended.
        self.assertEqual(run(main, "--readme", str(readme)).returncode, 0)
        self.assertEqual(readme.read_text(), content)

    def test_refuses_what_is_not_bench_json_and_a_readme_without_markers(self):
        bad = self.write("bad.json", {"results": []})
        out = run(bad)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("is not dacrt-bench JSON", out.stderr)
        main = self.write("main.json", bench([result("hall", "primary", 512, "afra", 1.0),
                                              result("hall", "primary", 512, "ours", 1.0)]))
        readme = self.path / "README.md"
        readme.write_text("no markers\n")
        out = run(main, "--readme", str(readme))
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("has no <!-- seed-table:begin -->", out.stderr)
        self.assertEqual(readme.read_text(), "no markers\n")


if __name__ == "__main__":
    unittest.main()
