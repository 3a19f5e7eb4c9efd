"""Free text as C99 string literals (the Jinja filter ``c_string``): nothing reaches generated C
unescaped."""


def c_string_literal(text, indent="     "):
    """``text`` as C string literals, one per source line (adjacent literals concatenate).

    Backslash, double quote and ``?`` (trigraphs) are escaped, a newline becomes ``\\n`` and every
    byte outside printable ASCII becomes a three-digit octal escape (so a following digit cannot
    extend it).

    Examples
    --------
    >>> print(c_string_literal('say "hi"??'))
    "say \\"hi\\"\\?\\?"
    >>> print(c_string_literal("two\\nlines"))
    "two\\n"
         "lines"
    """
    pieces = []
    lines = text.split("\n")
    for number, line in enumerate(lines):
        tail = "\n" if number < len(lines) - 1 else ""
        escaped = []
        for byte in (line + tail).encode("utf-8"):
            char = chr(byte)
            if char in '\\"?':
                escaped.append("\\" + char)
            elif char == "\n":
                escaped.append("\\n")
            elif 32 <= byte < 127:
                escaped.append(char)
            else:
                escaped.append(f"\\{byte:03o}")
        pieces.append('"' + "".join(escaped) + '"')
    return f"\n{indent}".join(pieces)
