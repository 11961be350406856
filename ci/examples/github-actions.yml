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
  # The nightly suite in four shards writing to one PostgreSQL store (a repository secret holds its
  # URI); each shard's gates compare with the store's history of this branch and CPU model, and the
  # last job merges the shards into one run folder whose exit code gates the pipeline.
  nightly:
    if: github.event_name == 'schedule'
    runs-on: [self-hosted, debian-12]
    strategy:
      matrix: {shard: [1, 2, 3, 4]}
    env:
      SHADOWBENCH_STORE: ${{ secrets.SHADOWBENCH_STORE }}
    steps:
      - uses: actions/checkout@v4
      - run: ci/setup && ci/build
      - run: build/shadowbench run suites/nightly.json --shard ${{ matrix.shard }}/4 --baseline-from-store --out out/nightly-${{ matrix.shard }}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: nightly-${{ matrix.shard }}
          path: out/nightly-${{ matrix.shard }}
  nightly-merge:
    needs: nightly
    if: always() && github.event_name == 'schedule'
    runs-on: [self-hosted, debian-12]
    steps:
      - uses: actions/checkout@v4
      - run: ci/setup && ci/build
      - uses: actions/download-artifact@v4
        with:
          pattern: nightly-*
          path: out
      - run: build/shadowbench merge out/nightly-1 out/nightly-2 out/nightly-3 out/nightly-4 --out out/nightly
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: nightly
          path: out/nightly
