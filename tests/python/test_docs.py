"""The documentation's links resolve: every image and relative link in README.md
and in the Markdown files under docs/ names a file of the checkout."""

import os
import re
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def markdown_files():
    yield os.path.join(ROOT, "README.md")
    for folder, _, files in os.walk(os.path.join(ROOT, "docs")):
        for name in sorted(files):
            if name.endswith(".md"):
                yield os.path.join(folder, name)


class LinksTest(unittest.TestCase):
    def test_relative_links_resolve(self):
        checked = 0
        for path in markdown_files():
            with open(path, encoding="utf-8") as f:
                text = f.read()
            for target in LINK.findall(text):
                if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                    continue  # a web address or an anchor in the page
                file = os.path.normpath(os.path.join(os.path.dirname(path), target.split("#")[0]))
                with self.subTest(page=os.path.relpath(path, ROOT), link=target):
                    self.assertTrue(os.path.exists(file), f"{os.path.relpath(path, ROOT)} links to a missing {target}")
                checked += 1
        self.assertGreater(checked, 6)  # the README's screenshots at least


if __name__ == "__main__":
    unittest.main()
