"""MkDocs hooks: the pages' pictures are the golden samples of ../samples/.

A page links a sample as ``../samples/NAME.svg``, which resolves in the repository itself.
MkDocs only knows files inside docs/, so these hooks add samples/*.svg to the site as
``samples/NAME.svg`` and rewrite the pages' links to that path before MkDocs checks them: a
picture that does not exist is still a broken link, and strict mode fails on it.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

SAMPLES = Path(__file__).resolve().parent.parent / "samples"


def on_files(files: Any, config: Any) -> Any:
    from mkdocs.structure.files import File

    for svg in sorted(SAMPLES.glob("*.svg")):
        files.append(
            File(
                f"samples/{svg.name}",
                src_dir=str(SAMPLES.parent),
                dest_dir=config["site_dir"],
                use_directory_urls=config["use_directory_urls"],
            )
        )
    return files


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    depth = page.file.src_uri.count("/")
    up = re.escape("../" * depth)
    return re.sub(rf"\]\(({up})\.\./samples/", r"](\1samples/", markdown)
