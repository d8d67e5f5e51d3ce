# GitHub Actions: check a protocol's timings against a committed baseline file on every
# push and pull request, and publish the JUnit report (docs/check.md).
# Copy to .github/workflows/swarmsim-check.yml of the repository that holds your
# scenarios and baseline files, with swarmsim in it as a git submodule at swarmsim/
# (`git submodule add <swarmsim repository> swarmsim`): the submodule pins the version
# the baseline was recorded with.
name: swarmsim check
on: [push, pull_request]

jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:12          # swarmsim's scripts/setup-deps.sh installs Debian 12 packages
    permissions:
      contents: read
      checks: write               # the JUnit report's check run
    steps:
      - name: Tools the checkout needs
        run: apt-get update -q && apt-get install -y -q --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
        with:
          submodules: recursive
      - name: Install and build swarmsim (as its README does)
        run: |
          swarmsim/scripts/setup-deps.sh
          make -C swarmsim build
          echo "$PWD/swarmsim/build/bin" >> "$GITHUB_PATH"
      - name: Check the timings against the baseline
        run: swarmsim check scenarios/takeoff.yaml --baseline baselines/takeoff.json --junit swarmsim-check.xml
      - name: Keep the runs of a failed check
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: swarmsim-runs
          path: runs/check
      - name: Publish the JUnit report
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: swarmsim-check.xml
