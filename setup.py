"""Build hook: the top-level ``templates/`` folder (part of the project's layout) ships inside the
wheel as ``symrep/templates/``, where :mod:`symrep.codegen.templates` finds it when symrep is not
run from its source tree. Everything else is declared in pyproject.toml."""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

TEMPLATES = Path(__file__).resolve().parent / "templates"


class BuildPyWithTemplates(build_py):
    """``build_py`` that also copies ``templates/**/*.jinja`` to ``<build>/symrep/templates/``."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return   # an editable install reads templates/ from the source tree
        target = Path(self.build_lib) / "symrep" / "templates"
        shutil.copytree(TEMPLATES, target, dirs_exist_ok=True,
                        ignore=lambda folder, names: [n for n in names if not (n.endswith(".jinja")
                                                                              or (Path(folder) / n).is_dir())])


setup(cmdclass={"build_py": BuildPyWithTemplates})
