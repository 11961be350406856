#!/usr/bin/env python3
"""The suite schema accepts the repository's suites and rejects the malformed inputs it can express."""
import copy
import json
import pathlib
import sys
import unittest

import jsonschema

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
VALID = [ROOT / "suites/smoke.json", ROOT / "suites/nightly.json", ROOT / "scene/tests/data/suites/rich.json"]

BASE = {
    "name": "base",
    "description": "d",
    "camera": {"eye": [0, 5, 10], "target": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, -1, 0]}],
    "geometry": [{"procedural": "grazing_ground"}],
}

# Each: a label and a function that breaks a copy of BASE (within one scenario).
BREAKS = {
    "unknown_key": lambda s: s.update(frame=3),
    "zero_width": lambda s: s.update(resolution=[0, 10]),
    "frames_string": lambda s: s.update(frames="8"),
    "bad_depth_mode": lambda s: s.update(renderer={"depth_mode": "jitter"}),
    "unknown_light_type": lambda s: s["lights"].__setitem__(0, {"type": "area", "direction": [0, -1, 0]}),
    "directional_with_radius": lambda s: s["lights"][0].update(radius=1),
    "procedural_and_gltf": lambda s: s["geometry"][0].update(gltf="a.gltf"),
    "params_on_gltf": lambda s: s["geometry"].__setitem__(0, {"gltf": "a.gltf", "params": {}}),
    "camera_path_and_eye": lambda s: s["camera"].update(path=[{"t": 0, "eye": [0, 1, 0], "target": [0, 0, 0]}]),
    "bad_comparison": lambda s: s.update(gates=[{"metric": "rmse", "comparison": "==", "threshold": 1}]),
    "gate_without_threshold": lambda s: s.update(gates=[{"metric": "rmse"}]),
    "control_renames": lambda s: s.update(known_bad=[{"name": "x", "description": "d", "set": {"name": "y"}}]),
    "control_empty_set": lambda s: s.update(known_bad=[{"name": "x", "description": "d", "set": {}}]),
    "bad_name": lambda s: s.update(name="has space"),
    "lod_too_high": lambda s: s["geometry"][0].update(lod=9),
    "delay_unknown_pass": lambda s: s.update(renderer={"debug": {"delay_ms": {"raytrace": 1}}}),
    "shadow_map_hybrid_negative": lambda s: s.update(renderer={"shadow_maps": {"enabled": True, "ray_traced_distance": -1}}),
    "shadow_map_blend_width_text": lambda s: s.update(renderer={"shadow_maps": {"enabled": True, "ray_traced_distance": 9, "blend_width": "wide"}}),
    "gate_against_accumulated": lambda s: s.update(gates=[{"metric": "rmse", "against": "accumulated", "threshold": 1}]),
    "shadow_map_resolution_range": lambda s: s.update(renderer={"shadow_maps": {"enabled": True, "resolution": 8192}}),
    "shadow_map_cascades_range": lambda s: s.update(renderer={"shadow_maps": {"enabled": True, "cascades": 0}}),
    "gate_on_final": lambda s: s.update(gates=[{"metric": "rmse", "buffer": "final", "threshold": 1}]),
    "unknown_generator": lambda s: s["geometry"][0].update(procedural="teapot"),
    "unknown_generator_param": lambda s: s["geometry"][0].update(params={"panes": 2}),
    "generator_param_range": lambda s: s["geometry"][0].update(params={"cells": 0}),
    "generator_param_integer": lambda s: s["geometry"][0].update(params={"posts": 2.5}),
    "control_sets_gates": lambda s: s.update(known_bad=[{"name": "x", "description": "d", "set": {"gates": []}}]),
    "light_keyframe_key_of_another_type": lambda s: s["lights"][0].update(
        keyframes=[{"t": 0, "position": [0, 1, 0]}, {"t": 1, "direction": [0, -1, 0]}]),
    "camera_path_and_fov": lambda s: s.update(camera={"fov_y_deg": 40, "path": [{"t": 0, "eye": [0, 1, 0], "target": [0, 0, 0]}]}),
}


class SuiteSchema(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        schema = json.loads((HERE / "suite.schema.json").read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        cls.validator = jsonschema.Draft202012Validator(schema)

    def test_repository_suites_are_valid(self):
        for f in VALID:
            with self.subTest(file=f.name):
                errors = [e.message for e in self.validator.iter_errors(json.loads(f.read_text()))]
                self.assertEqual(errors, [])

    def test_base_is_valid(self):
        self.assertTrue(self.validator.is_valid({"scenarios": [BASE]}))

    def test_defaults_may_supply_what_a_scenario_leaves_out(self):
        # Objects merge key by key: a scenario's camera may change only the field of view.
        scenario = {k: v for k, v in BASE.items() if k != "camera"}
        scenario["camera"] = {"fov_y_deg": 30}
        suite = {"defaults": {"camera": BASE["camera"]}, "scenarios": [scenario]}
        self.assertEqual([e.message for e in self.validator.iter_errors(suite)], [])

    def test_defaults_cannot_hold_per_scenario_keys(self):
        for key in ["name", "description", "known_bad"]:
            with self.subTest(key=key):
                self.assertFalse(self.validator.is_valid({"defaults": {key: BASE.get(key, [])}, "scenarios": [BASE]}))

    def test_malformed_scenarios_are_rejected(self):
        for label, brk in BREAKS.items():
            with self.subTest(case=label):
                s = copy.deepcopy(BASE)
                brk(s)
                self.assertFalse(self.validator.is_valid({"scenarios": [s]}), f"{label} accepted")


if __name__ == "__main__":
    sys.exit(unittest.main())
