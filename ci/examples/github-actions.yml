# shadowbench in GitHub Actions on a Debian 12 runner image (self-hosted or container). Each shard's
# run folder is uploaded whole: download it and open report.html (its images lie beside it).
name: shadowbench
on:
  push:
  pull_request:
  schedule: [{cron: "0 2 * * *"}]
jobs:
  test:
    runs-on: [self-hosted, debian-12]
    steps:
      - uses: actions/checkout@v4
      - run: ci/test
  smoke:
    runs-on: [self-hosted, debian-12]
    strategy:
      matrix: {shard: [1, 2]}
    steps:
      - uses: actions/checkout@v4
      - run: ci/setup && ci/build
      - run: build/shadowbench run suites/smoke.json --shard ${{ matrix.shard }}/2 --out out/smoke-${{ matrix.shard }}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: smoke-${{ matrix.shard }}
          path: out/smoke-${{ matrix.shard }}
  # Every test under AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer (ci/sanitize):
  # too long for every push, so nightly, on a runner of its own.
  sanitize:
    if: github.event_name == 'schedule'
    runs-on: [self-hosted, debian-12]
    timeout-minutes: 360
    steps:
      - uses: actions/checkout@v4
      - run: ci/sanitize
  # The nightly suite in four shards on four runners, each uploading its run folder to one
  # `shadowbench serve` backed by PostgreSQL (its address a repository variable, its token a secret);
  # a shard's own exit code does not stop the pipeline: the last job merges the shards into one run
  # folder, whose exit code gates, and then fails on any change point or drift the history analysis
  # found in this night's runs (`history --group`, read from the service's store).
  # ci/examples/local-shards runs the same flow on one machine.
  nightly:
    if: github.event_name == 'schedule'
    runs-on: [self-hosted, debian-12]
    strategy:
      fail-fast: false
      matrix: {shard: [1, 2, 3, 4]}
    env:
      SHADOWBENCH_TOKEN: ${{ secrets.SHADOWBENCH_TOKEN }}
      OUT_DIR: out/nightly-${{ matrix.shard }}
      FALSE_ALARM_RUNS: 0
    steps:
      - uses: actions/checkout@v4
      - run: ci/nightly --shard ${{ matrix.shard }}/4 --run-group gha-${{ github.run_id }} --upload ${{ vars.SHADOWBENCH_URL }}
        continue-on-error: true
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: nightly-${{ matrix.shard }}
          path: out/nightly-${{ matrix.shard }}
  nightly-merge:
    needs: nightly
    if: always() && github.event_name == 'schedule'
    runs-on: [self-hosted, debian-12]
    env:
      SHADOWBENCH_STORE: ${{ secrets.SHADOWBENCH_STORE }}
    steps:
      - uses: actions/checkout@v4
      - run: ci/setup && ci/build
      - uses: actions/download-artifact@v4
        with:
          pattern: nightly-*
          path: out
      - run: build/shadowbench merge out/nightly-1 out/nightly-2 out/nightly-3 out/nightly-4 --out out/nightly
      - run: build/shadowbench history --group gha-${{ github.run_id }} --findings-only
        if: always()
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: nightly
          path: out/nightly
