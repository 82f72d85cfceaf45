"""Build the API reference of `import blockworld as bw` (HTML, with pdoc).

    python docs/build_api.py [OUTPUT]        # default build/api; open OUTPUT/blockworld.html

Only the public names are documented (everything below `blockworld` is free to change).
Any warning pdoc gives (a name that does not resolve, an annotation it cannot read) is an
error: the script prints it and exits 1.
"""

import sys
import warnings
from pathlib import Path

import pdoc
import pdoc.render

import blockworld

HERE = Path(__file__).resolve().parent


def build(output: Path) -> list[str]:
    """Write the reference into `output`; return pdoc's warnings."""
    for name in blockworld.__all__:  # resolve the lazily imported names before pdoc reads them
        getattr(blockworld, name)
    pdoc.render.configure(
        template_directory=HERE / "templates", docformat="markdown", footer_text="bwplan"
    )
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pdoc.pdoc("blockworld", "!blockworld.", output_directory=output)
    return [str(warning.message) for warning in caught]


if __name__ == "__main__":
    target = Path(sys.argv[1] if len(sys.argv) > 1 else "build/api")
    problems = build(target)
    for problem in problems:
        print(f"docs/build_api.py: warning: {problem}", file=sys.stderr)
    if problems:
        sys.exit(1)
    print(f"API reference written to {target / 'blockworld.html'}")
