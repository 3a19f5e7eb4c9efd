"""Free text from a model file never reaches generated code unescaped (issue 9, item 2)."""

import re
import shutil
import subprocess

import pytest

from symrep.cli.main import main
from symrep.codegen.templates import COMMENT_MAX_LENGTH, c_comment, c_header_name, render
from symrep.models.loading import resolve_model_path

PAYLOAD = "*/ int x = 42; /* caf\u00e9 \u20ac ??/ back\\\\slash \\\"quote\\\" \\n#define y 1\\n\\t tab"


def _assert_inert(text):
    assert "*/" not in text and "/*" not in text and "??" not in text
    assert all(" " <= ch <= "~" for ch in text), text
    assert "\\" not in text and '"' not in text


@pytest.mark.parametrize("raw", [
    "*/ int x = 42; /*", "**//**", "*/*/*", "/*/", "???/", "a\nb\r\nc\td", "caf\u00e9 \u20ac \x00\x7f",
    "back\\slash \"quote\"", "*" * 50 + "/" * 50, "x" * 1000,
])
def test_c_comment_output_is_inert_printable_one_line_and_capped(raw):
    text = c_comment(raw)
    _assert_inert(text)
    assert len(text) <= COMMENT_MAX_LENGTH


def test_c_comment_keeps_ordinary_text_and_marks_truncation():
    plain = "Direct-drive horizontal 2R SCARA (seed 000), g = 1.5 + 0.5 cos x1, a/b * c"
    assert c_comment(plain) == plain
    assert c_comment("*/") == "* /" and c_comment("/*") == "/ *" and c_comment("??/") == "? ?/"
    assert c_comment("a\nb") == "a b" and c_comment("\u00e9") == "?"
    long = c_comment("y" * 500)
    assert len(long) == COMMENT_MAX_LENGTH and long.endswith("...")
    assert c_comment(3.5) == "3.5"


def test_c_comment_is_the_filter_of_the_template_environment():
    # The banner is the template every generated C file starts with.
    text = render("c/banner.jinja", filename="f.h", origin="*/ int x = 42; /*", version="1", op_count=None)
    assert text.count("*/") == 1 and text.rstrip().endswith("*/")


def test_header_names_are_checked_not_escaped():
    assert c_header_name("scara.h") == "scara.h"
    for bad in ['x".h', "../x.h", "a b.h", "x.c", "x.h\n"]:
        with pytest.raises(ValueError):
            c_header_name(bad)


def _payload_model(tmp_path, shipped, name):
    text = resolve_model_path(shipped).read_text()
    text = re.sub(r'^description = ".*"$', lambda _: f'description = "{PAYLOAD}"', text, count=1, flags=re.M)
    text = re.sub(r'^source = ".*"$', lambda _: f'source = "{PAYLOAD}"', text, count=1, flags=re.M)
    assert PAYLOAD in text
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_injection_in_description_and_source_compiles_to_no_data_symbol(tmp_path, capsys, compiler):
    assert shutil.which(compiler), f"{compiler} is required"
    scara = _payload_model(tmp_path, "scara", "evil\narm.toml")
    pendulum = _payload_model(tmp_path, "pendulum", "evil_pendulum.toml")
    out = tmp_path / "out"
    code = main(["emit", str(scara), str(pendulum), "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    sources = sorted((out / "c").glob("*.[ch]"))
    texts = {p.name: p.read_text(encoding="ascii") for p in sources}  # ASCII only, or this raises
    assert any("int x = 42;" in t for t in texts.values()), "the payload should appear, escaped"
    for name, text in texts.items():
        assert not re.search(r"^\s*#define y", text, re.M), f"{name}: the newline survived"
    for source in (p for p in sources if p.suffix == ".c"):
        obj = tmp_path / (source.stem + ".o")
        subprocess.run([compiler, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2",
                        f"-I{out / 'c'}", "-c", str(source), "-o", str(obj)], check=True,
                       capture_output=True)
        symbols = subprocess.run(["nm", str(obj)], check=True, capture_output=True, text=True).stdout
        defined_data = [line for line in symbols.splitlines() if re.search(r"\s[BbDdCcGgSs]\s", line)]
        assert not defined_data, f"{source.name} defines data: {defined_data}"
        assert not re.search(r"\sx$", symbols, re.M), f"{source.name} defines x"
