# shadowbench in GitLab CI on Debian 12 runners; the nightly job runs from a schedule. The whole run
# folder is the artefact: report.html opens from it (its images lie beside it), junit.xml feeds
# GitLab's test report, benchmark.json compares with compare.py.
image: debian:bookworm
stages: [test, quality, gate]
test:
  stage: test
  script: [ci/test]
smoke:
  stage: quality
  parallel: 2
  script:
    - ci/setup && ci/build
    - build/shadowbench run suites/smoke.json --shard ${CI_NODE_INDEX}/${CI_NODE_TOTAL} --out out/smoke
  artifacts:
    when: always
    paths: [out/smoke]
    reports: {junit: out/smoke/junit.xml}
# Every test under AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer (ci/sanitize):
# too long for every push, so from the schedule only.
sanitize:
  stage: quality
  rules: [{if: '$CI_PIPELINE_SOURCE == "schedule"'}]
  timeout: 6h
  script: [ci/sanitize]
# The nightly suite in four shards, each uploading its run folder to one `shadowbench serve` backed by
# PostgreSQL (SHADOWBENCH_URL and SHADOWBENCH_TOKEN are CI/CD variables); the merge job gates on the
# merged run's exit code and on what the history analysis found in this pipeline's runs.
# ci/examples/local-shards runs the same flow on one machine.
nightly:
  stage: quality
  rules: [{if: '$CI_PIPELINE_SOURCE == "schedule"'}]
  parallel: 4
  allow_failure: true
  variables: {OUT_DIR: out/nightly-$CI_NODE_INDEX, FALSE_ALARM_RUNS: "0"}
  script:
    - ci/nightly --shard ${CI_NODE_INDEX}/${CI_NODE_TOTAL} --run-group gl-${CI_PIPELINE_ID} --upload ${SHADOWBENCH_URL}
  artifacts:
    when: always
    paths: [out/nightly-*]
nightly-merge:
  stage: gate
  rules: [{if: '$CI_PIPELINE_SOURCE == "schedule"', when: always}]
  needs: [{job: nightly, artifacts: true}]
  script:
    - ci/setup && ci/build
    - build/shadowbench merge out/nightly-1 out/nightly-2 out/nightly-3 out/nightly-4 --out out/nightly
    - build/shadowbench history --store ${SHADOWBENCH_STORE} --group gl-${CI_PIPELINE_ID} --findings-only
  artifacts:
    when: always
    paths: [out/nightly]
    reports: {junit: out/nightly/junit.xml}
