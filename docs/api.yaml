openapi: 3.1.0
info:
  title: shadowbench service
  version: "1"
  description: >
    The API `shadowbench serve` answers (docs/service.md): runs, series and the history analysis's
    findings read from a results store, and ingest of finished run folders from CI runners.
    tests/check_api.py checks every response schema below against real answers.
paths:
  /api/runs:
    get:
      summary: The newest runs matching the filters, newest first
      parameters:
        - {name: suite, in: query, schema: {type: string}, description: a suite's name or file}
        - {name: branch, in: query, schema: {type: string}}
        - {name: device, in: query, schema: {type: string}}
        - {name: cpu_model, in: query, schema: {type: string}}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, default: 100}}
      responses:
        "200": {description: runs, content: {application/json: {schema: {type: array, items: {$ref: "#/components/schemas/Run"}}}}}
        "400": {$ref: "#/components/responses/Error"}
    post:
      summary: Ingest one finished run folder
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          multipart/form-data:
            schema:
              type: object
              required: [report]
              properties:
                report: {type: string, contentMediaType: application/json, description: the run's report.json}
                artefact:
                  type: array
                  items: {type: string, contentMediaType: application/octet-stream}
                  description: one part per other file of the folder, its file name the path inside the folder
      responses:
        "201": {description: stored, content: {application/json: {schema: {$ref: "#/components/schemas/UploadResult"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "413": {description: the request is larger than the service's limit}
        "500": {$ref: "#/components/responses/Error"}
  /api/runs/{id}:
    get:
      summary: One run, its scenarios' statuses and the files kept of it
      parameters: [{name: id, in: path, required: true, schema: {type: string}}]
      responses:
        "200": {description: the run, content: {application/json: {schema: {$ref: "#/components/schemas/RunDetail"}}}}
        "404": {$ref: "#/components/responses/Error"}
  /api/runs/{id}/files/{path}:
    get:
      summary: A file of the run folder as stored (report.html, report.json, previews)
      parameters:
        - {name: id, in: path, required: true, schema: {type: string}}
        - {name: path, in: path, required: true, schema: {type: string}}
      responses:
        "200": {description: the file's bytes}
        "404": {$ref: "#/components/responses/Error"}
  /api/series:
    get:
      summary: Series with their values, oldest first, and their findings
      parameters:
        - {name: suite, in: query, schema: {type: string}}
        - {name: scenario, in: query, schema: {type: string}, description: a glob}
        - {name: metric, in: query, schema: {type: string}, description: "a glob over series names (metric keys, pass_ms/<pass>, pass_ratio/<pass>)"}
        - {name: branch, in: query, schema: {type: string}}
        - {name: device, in: query, schema: {type: string}}
        - {name: runs, in: query, schema: {type: integer, minimum: 1, default: 1000}}
      responses:
        "200": {description: series, content: {application/json: {schema: {type: array, items: {$ref: "#/components/schemas/Series"}}}}}
  /api/changes:
    get:
      summary: The history analysis's findings (docs/history.md), oldest first
      parameters:
        - {name: suite, in: query, schema: {type: string}}
        - {name: scenario, in: query, schema: {type: string}}
        - {name: metric, in: query, schema: {type: string}}
        - {name: branch, in: query, schema: {type: string}}
        - {name: after, in: query, schema: {type: string}, description: only findings newer than this run}
        - {name: group, in: query, schema: {type: string}, description: "only findings the runs of this run group made (a step's first run after it, a drift's last run)"}
      responses:
        "200": {description: findings, content: {application/json: {schema: {type: array, items: {$ref: "#/components/schemas/Finding"}}}}}
        "404": {$ref: "#/components/responses/Error"}
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer, description: SHADOWBENCH_TOKEN}
  responses:
    Error:
      description: what was wrong
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
  schemas:
    Error:
      type: object
      additionalProperties: false
      required: [error]
      properties: {error: {type: string}}
    Device:
      type: object
      additionalProperties: false
      required: [name, driver, driver_version, mesa_version]
      properties:
        name: {type: string}
        driver: {type: string}
        driver_version: {type: string}
        mesa_version: {type: string}
    RunFields:
      type: object
      required: [id, group, complete, suites, suite_hash, start, end, commit, branch, host, cpu_model, shard, device, exit_code, scenarios]
      properties:
        id: {type: string}
        group: {type: string}
        complete: {type: boolean}
        suites: {type: array, items: {type: string}}
        suite_hash: {type: string}
        start: {type: string}
        end: {type: [string, "null"]}
        commit: {type: [string, "null"]}
        branch: {type: [string, "null"]}
        host: {type: string}
        cpu_model: {type: string}
        shard: {type: string}
        device: {$ref: "#/components/schemas/Device"}
        exit_code: {type: [integer, "null"], description: null while the run is incomplete}
        scenarios: {type: integer, minimum: 0}
    Run:
      allOf: [{$ref: "#/components/schemas/RunFields"}]
      unevaluatedProperties: false
    RunDetail:
      allOf: [{$ref: "#/components/schemas/RunFields"}]
      unevaluatedProperties: false
      required: [scenario_statuses, artefacts, run_dir]
      properties:
        scenario_statuses:
          type: object
          additionalProperties: {enum: [pass, fail, inconclusive, error]}
        artefacts: {type: array, items: {type: string}}
        run_dir: {type: string}
    SeriesKey:
      type: object
      required: [suite, scenario, branch, device, driver_version, mesa_version, cpu_model]
      properties:
        suite: {type: string}
        scenario: {type: string}
        branch: {type: string}
        device: {type: string}
        driver_version: {type: string}
        mesa_version: {type: string}
        cpu_model: {type: string}
    Finding:
      allOf: [{$ref: "#/components/schemas/SeriesKey"}]
      unevaluatedProperties: false
      required: [series, kind, run, run_start, run_commit, first_run, last_run, before, after, absolute, relative, p_value, slope_per_run, relative_slope_per_run, found_by]
      properties:
        series: {type: string}
        kind: {enum: [step, drift]}
        run: {type: string, description: "a step: the first run after it; a drift: the first run it spans"}
        run_start: {type: string}
        run_commit: {type: string, description: that run's commit}
        first_run: {type: string}
        last_run: {type: string}
        before: {type: number}
        after: {type: number}
        absolute: {type: number}
        relative: {type: [number, "null"]}
        p_value: {type: number, minimum: 0, maximum: 1}
        slope_per_run: {type: [number, "null"]}
        relative_slope_per_run: {type: [number, "null"]}
        found_by: {type: string}
    Series:
      allOf: [{$ref: "#/components/schemas/SeriesKey"}]
      unevaluatedProperties: false
      required: [series, points, gates, findings]
      properties:
        series: {type: string}
        points:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [run, start, value]
            properties:
              run: {type: string}
              start: {type: string}
              value: {type: number}
              spread: {type: number, minimum: 0, description: "the metric's standard deviation over the run's seed offsets, where it had several"}
        gates:
          type: array
          description: the newest run's gates on this series; a cost gate's threshold is a relative minimum change
          items:
            type: object
            additionalProperties: false
            required: [name, comparison, threshold]
            properties: {name: {type: string}, comparison: {enum: ["<=", "<", ">=", ">", baseline]}, threshold: {type: number}}
        findings: {type: array, items: {$ref: "#/components/schemas/Finding"}}
    UploadResult:
      type: object
      additionalProperties: false
      required: [run, scenarios, artefacts, new_findings]
      properties:
        run: {type: string}
        scenarios: {type: integer, minimum: 0}
        artefacts: {type: integer, minimum: 1}
        new_findings: {type: integer, minimum: 0}
        bench_run: {type: string, description: "the run <run>-bench holding the upload's bench/<binary>.json benchmarks, when it had any"}
        benchmarks: {type: integer, minimum: 0}
