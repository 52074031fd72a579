# Sphinx configuration of the lammps-mca user guide: `cmake --build build --target doc` writes
# build/doc/html (Debian: python3-sphinx).  The pages link to each other as `text <page.rst>`__
# so that they also read as plain reStructuredText (GitHub, docutils); the HTML build turns those
# links into links to the pages' HTML.
import re

from pygments.lexer import RegexLexer, bygroups
from pygments.token import Comment, Keyword, Name, Number, String, Text, Operator

project = "lammps-mca"
author = "the lammps-mca developers"
copyright = "2026, the lammps-mca developers"
root_doc = "index"
exclude_patterns = ["_build"]
html_theme = "alabaster"
html_static_path = []
html_show_sourcelink = False
highlight_language = "none"


class LammpsLexer(RegexLexer):
    """LAMMPS input scripts: the command word, comments, variables, numbers, quoted text"""

    name = "LAMMPS"
    aliases = ["lammps"]
    tokens = {
        "root": [
            (r"#.*?$", Comment.Single),
            (r"^(\s*)([a-z_][a-z0-9_/]*)", bygroups(Text, Keyword)),
            (r"\$\{[^}]*\}|\$\([^)]*\)|\bv_\w+|\bc_\w+(\[\d+\])?|\bf_\w+(\[\d+\])?", Name.Variable),
            (r'"[^"]*"|\'[^\']*\'', String),
            (r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\b", Number),
            (r"&\s*$", Operator),
            (r"\s+", Text),
            (r"[^\s#$\"']+", Text),
        ]
    }


RST_LINK = re.compile(r"^([\w./-]*?)\.rst(#.*)?$")


def rst_links_to_html(app, doctree, docname):
    """`text <page.rst>`__ and `text <page.rst#anchor>`__ point at page.html in the build"""
    from docutils import nodes

    for ref in doctree.traverse(nodes.reference):
        uri = ref.get("refuri", "")
        match = RST_LINK.match(uri)
        if match and "://" not in uri:
            ref["refuri"] = match.group(1) + ".html" + (match.group(2) or "")


def setup(app):
    app.add_lexer("LAMMPS", LammpsLexer)
    app.connect("doctree-resolved", rst_links_to_html)
    return {"parallel_read_safe": True}
