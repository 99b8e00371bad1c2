#!/usr/bin/env python3
"""Writes fuzz/scene.dict, the libFuzzer dictionary of the scene format: every key and enum word
the loader's sources spell (lowercase identifiers in double quotes under core/scene/), and the
JSON punctuation. tests/fuzz_dictionary_test.cpp checks that no loader key is missing from it."""
import pathlib
import re

root = pathlib.Path(__file__).resolve().parent.parent
words = set()
for path in sorted((root / "core" / "scene").glob("*.[ch]*")):
    words.update(re.findall(r'"([a-z][a-z0-9_]{1,30})"', path.read_text()))
lines = ["# The scene format's keys and words, from core/scene/ (fuzz/make_dictionary.py writes this file)."]
lines += [f'"\\"{w}\\""' for w in sorted(words)]
lines += ['"{"', '"}"', '"["', '"]"', '":"', '","', '"true"', '"false"', '"null"', '"-1e308"', '"1e309"',
          '"NaN"', '"0.5"', '"-0"', '"\\\\u0000"']
(root / "fuzz" / "scene.dict").write_text("\n".join(lines) + "\n")
print(len(words), "words")
