# Compares the methods on the scene set kept in the repository (client/python/examples/scenes.toml: the built-in
# Cornell box, and the bunny of ../shared/scenes/ when that folder is beside the checkout), uploads the report
# folder (report.json, report.md, PNG and SVG plots) as an artifact and adds report.md to the job summary. The job
# fails when a gate fails (`dacrt compare` exits 3): afra and ours not bit-identical, or ours slower than
# --min-speedup against afra in every repeat. Runs in Debian 12, the system the README's commands set up.
name: compare

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:
    inputs:
      repeat:
        description: renders per scene and method (medians are reported)
        default: "3"

jobs:
  compare:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 60
    steps:
      - name: Install git (checkout keeps the history for the report's commit)
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Mark the checkout safe for git in the container
        run: git config --global --add safe.directory "$GITHUB_WORKSPACE"
      - name: Build (installs the Debian packages)
        run: bash scripts/build.sh
      - name: Install the Python client into .venv
        run: bash scripts/lib/python_venv.sh ./client/python
      - name: Compare the methods
        env:
          DACRT_NO_PROGRESS: "1"
        run: >-
          .venv/bin/dacrt compare --scenes client/python/examples/scenes.toml
          --start-server build/server/dacrt-server --methods afra,ours,embree
          --repeat "${{ github.event.inputs.repeat || '3' }}" --report out/compare
      - name: Add report.md to the job summary
        if: always()
        run: |
          if [ -f out/compare/report.md ]; then cat out/compare/report.md >> "$GITHUB_STEP_SUMMARY"; fi
      - name: Upload the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: dacrt-compare-report
          path: out/compare/
          if-no-files-found: warn
