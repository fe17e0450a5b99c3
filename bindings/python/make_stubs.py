"""Writes the type stub of footfall's compiled module, `_footfall.pyi`, from the
module itself: the signatures pybind11 puts on the first line of each
docstring, so the stub is never a second copy to keep in step by hand.

    python3 make_stubs.py OUT.pyi      (with the built package on PYTHONPATH)

numpy shapes (`numpy.ndarray[numpy.float64[2, 1]]`) become `numpy.ndarray`
and default values `...`, as a stub needs no more."""

import enum
import re
import sys

HEADER = '''"""Type stub of footfall's compiled module, written by make_stubs.py at build time."""

from typing import Any, Callable, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple, Union, overload

import numpy
'''

SIGNATURE = re.compile(r"^(?:\d+\. )?(\w*)\((.*)\)(?: -> (.+))?$")


def split_top(text, sep=","):
    """`text` split at `sep` outside brackets, parentheses and quotes."""
    parts, depth, quote, cur = [], 0, None, ""
    for ch in text:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{<":
            depth += 1
        elif ch in ")]}>":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append(cur.strip())
            cur = ""
            continue
        cur += ch
    if cur.strip():
        parts.append(cur.strip())
    return parts


def py_type(text):
    text = text.replace("footfall._footfall.", "")
    out, k = "", 0
    while k < len(text):  # numpy.ndarray[...] with its nested brackets becomes numpy.ndarray
        if text.startswith("numpy.ndarray[", k):
            depth, k = 0, k + len("numpy.ndarray")
            while True:
                depth += {"[": 1, "]": -1}.get(text[k], 0)
                k += 1
                if depth == 0:
                    break
            out += "numpy.ndarray"
        else:
            out += text[k]
            k += 1
    return out.strip() or "Any"


def arguments(text, method):
    out = []
    for k, arg in enumerate(split_top(text)):
        if arg in ("*", "/") or arg.startswith("*"):
            out.append(arg.split(":")[0])
            continue
        name, _, rest = arg.partition(":")
        annotation, eq, _ = rest.partition("=")
        name = name.strip()
        if method and k == 0 and name == "self":
            out.append("self")
            continue
        out.append("%s: %s%s" % (name, py_type(annotation), " = ..." if eq else ""))
    return ", ".join(out)


def signatures(obj):
    """(args, return) of each signature in a pybind11 docstring."""
    doc = getattr(obj, "__doc__", None) or ""
    found = []
    for line in doc.splitlines():
        m = SIGNATURE.match(line.strip())
        if m and m.group(1) in ("", getattr(obj, "__name__", m.group(1))):
            found.append((m.group(2), py_type(m.group(3) or "None")))
    # An overloaded function's docstring starts with its catch-all signature.
    specific = [f for f in found if f[0] != "*args, **kwargs"]
    return specific or found


def function(name, obj, indent="", method=False, static=False):
    sigs = signatures(obj) or [("*args: Any, **kwargs: Any", "Any")]
    lines = []
    for args, ret in sigs:
        if len(sigs) > 1:
            lines.append(indent + "@overload")
        if static:
            lines.append(indent + "@staticmethod")
        if method and not static and not args.startswith("self"):
            args = "self, " + args if args else "self"
        lines.append("%sdef %s(%s) -> %s: ..." % (indent, name, arguments(args, method), ret))
    return lines


def klass(name, cls):
    lines = ["class %s:" % name]
    members = getattr(cls, "__members__", None)
    if isinstance(members, dict):  # a pybind11 enum
        for member in members:
            lines.append("    %s: %s" % (member, name))
    for attr, value in sorted(cls.__dict__.items()):
        if attr.startswith("__") and attr not in ("__init__", "__call__", "__iter__", "__len__",
                                                    "__getitem__", "__eq__", "__repr__"):
            continue
        if attr.startswith("_") and not attr.startswith("__"):
            continue
        if isinstance(value, property):
            ret = (signatures(value.fget) or [("", "Any")])[0][1] if value.fget else "Any"
            if value.fset is not None:
                lines.append("    %s: %s" % (attr, ret))
            else:
                lines += ["    @property", "    def %s(self) -> %s: ..." % (attr, ret)]
        elif isinstance(value, staticmethod):
            lines += function(attr, value.__func__, "    ", method=True, static=True)
        elif callable(value):
            lines += function(attr, value, "    ", method=True)
        elif members is None or attr not in members:
            lines.append("    %s: %s" % (attr, type(value).__name__))
    if len(lines) == 1:
        lines.append("    ...")
    return lines


def stub(module):
    out = [HEADER]
    for name in sorted(dir(module)):
        if name.startswith("__") and name != "__version__":
            continue
        obj = getattr(module, name)
        if isinstance(obj, type):
            out += klass(name, obj) + [""]
        elif callable(obj):
            out += function(name, obj) + [""]
        else:
            out.append("%s: %s" % (name, type(obj).__name__))
    return "\n".join(out).rstrip() + "\n"


def main():
    # This script's folder holds the source package, which must not shadow the built one.
    sys.path = [p for p in sys.path if p and not p.endswith("bindings/python")]
    import footfall._footfall as module

    text = stub(module)
    compile(text, "_footfall.pyi", "exec")  # a stub that does not parse is not written
    with open(sys.argv[1], "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
