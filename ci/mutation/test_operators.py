"""ci/mutants' operators: each produces the bug it names, and none touches comments, preprocessor
lines, strings, templates or unary operators (a mutant there would test the compiler, not the suite)."""

import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from mutation.operators import apply, file_mutants, line_mutants  # noqa: E402


def afters(line, operator=None):
    return {m.after for m in line_mutants("f.glsl", 1, line) if operator in (None, m.operator)}


class Operators(unittest.TestCase):
    def test_comparisons_flip_and_move_by_one(self):
        self.assertEqual(afters("  if (dist > L.range) return 2u;", "relational"),
                         {"  if (dist >= L.range) return 2u;", "  if (dist < L.range) return 2u;"})

    def test_arithmetic_and_logic_swap(self):
        self.assertIn("  float v = a - b;", afters("  float v = a + b;", "arithmetic"))
        self.assertIn("  if (a || b) {", afters("  if (a && b) {", "logical"))

    def test_constants_double_halve_and_move_by_one(self):
        self.assertEqual(afters("  x = 0.5f;", "constant"), {"  x = 1.0f;", "  x = 0.25f;"})
        self.assertEqual(afters("  uint traced = 2u;", "constant"), {"  uint traced = 3u;", "  uint traced = 1u;"})

    def test_a_statement_is_dropped_and_a_term_zeroed(self):
        self.assertIn("  ;", afters("  sum += hit.visibility;", "statement"))
        self.assertIn("  float v = a;", afters("  float v = a + b.c;", "term"))

    def test_declarations_are_not_dropped(self):
        self.assertEqual(afters("  float v = a;", "statement"), set())

    def test_unary_minus_and_dereference_are_left_alone(self):
        self.assertEqual(afters("  x = -y;", "arithmetic"), set())
        self.assertEqual(afters("  f(a, *p);", "arithmetic"), set())

    def test_templates_comments_strings_and_preprocessor_are_left_alone(self):
        self.assertEqual(afters("  std::vector<int> v;"), set())
        self.assertEqual(afters("#define SB_PHASE 1"), set())
        self.assertEqual(afters("// a < b"), set())
        self.assertEqual(afters('  throw Error("a < b");', "relational"), set())
        self.assertEqual(afters("  x = y;  // 0.5 * z", "constant"), set())
        self.assertEqual(afters("layout(set = 0, binding = 3) buffer B { float v[]; };"), set())

    def test_block_comments_are_skipped(self):
        self.assertEqual(file_mutants("f.glsl", "/*\n  x = 0.5 * y;\n*/\n"), [])

    def test_a_mutant_applies_to_its_line_only_and_has_a_stable_id(self):
        text = "a\n  x = 0.5;\nb"
        m = next(m for m in file_mutants("f.glsl", text) if m.after == "  x = 1.0;")
        self.assertEqual(apply(m, text), "a\n  x = 1.0;\nb")
        moved = next(m2 for m2 in file_mutants("f.glsl", "c\n" + text) if m2.after == "  x = 1.0;")
        self.assertEqual(moved.id, m.id)  # the same mutant after an edit elsewhere in the file
        with self.assertRaises(ValueError):
            apply(m, "a\n  x = 2.0;\nb")


if __name__ == "__main__":
    unittest.main()
