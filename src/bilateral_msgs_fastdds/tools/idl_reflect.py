#!/usr/bin/env python3
"""Generate compile-time reflection for the project's IDL messages.

fastddsgen generates the C++ types and their CDR serialisation, but no field-level reflection
(its -typeobject output carries unqualified names, see docs/platform_notes.md, fastddsgen). The command-line tool, the
recorder and the tests need to walk every field of every message generically (JSON/YAML,
ros2msg schema text, exact round-trip checks), so this script reads the same IDL files and
writes one header with a `Reflect<T>` specialisation per struct.

Only the IDL subset used in idl/ is accepted (modules, structs, constants, primitive types,
strings, sequences, fixed arrays, scoped struct names); anything else is a clear error.

usage: idl_reflect.py OUTPUT_HEADER IDL_ROOT IDL_FILE...
       idl_reflect.py --msg OUTPUT_DIR IDL_ROOT IDL_FILE...   (ROS 2 .msg files, one per struct)
"""
import os
import re
import sys

PRIMITIVES = {
    # idl type: (C++ type, ros2msg type)
    "boolean": ("bool", "bool"),
    "octet": ("uint8_t", "byte"),
    "int8": ("int8_t", "int8"),
    "uint8": ("uint8_t", "uint8"),
    "int16": ("int16_t", "int16"),
    "uint16": ("uint16_t", "uint16"),
    "int32": ("int32_t", "int32"),
    "uint32": ("uint32_t", "uint32"),
    "int64": ("int64_t", "int64"),
    "uint64": ("uint64_t", "uint64"),
    "float": ("float", "float32"),
    "double": ("double", "float64"),
    "string": ("std::string", "string"),
}

TOKEN = re.compile(r"\s*(::|[A-Za-z_][A-Za-z0-9_]*|-?[0-9][0-9.eE+-]*|\"[^\"]*\"|[{}();<>,=\[\]])")


class IdlError(Exception):
    pass


def tokenize(text, path):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"^\s*#[^\n]*", "", text, flags=re.M)
    tokens, pos = [], 0
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        m = TOKEN.match(text, pos)
        if not m:
            raise IdlError(f"{path}: cannot parse near '{text[pos:pos + 30].strip()}'")
        tokens.append(m.group(1))
        pos = m.end()
    return tokens


class Parser:
    def __init__(self, tokens, path):
        self.t, self.i, self.path = tokens, 0, path
        self.structs, self.constants = [], {}

    def peek(self):
        return self.t[self.i] if self.i < len(self.t) else None

    def take(self, expected=None):
        tok = self.peek()
        if tok is None or (expected is not None and tok != expected):
            raise IdlError(f"{self.path}: expected '{expected}' but found '{tok}'")
        self.i += 1
        return tok

    def scoped_name(self):
        name = self.take()
        while self.peek() == "::":
            self.take("::")
            name += "::" + self.take()
        return name

    def type_spec(self):
        if self.peek() == "sequence":
            self.take()
            self.take("<")
            inner = self.type_spec()
            bound = None
            if self.peek() == ",":
                self.take(",")
                bound = int(self.take())
            self.take(">")
            return {"kind": "sequence", "of": inner, "bound": bound}
        name = self.scoped_name()
        if name in PRIMITIVES:
            return {"kind": "primitive", "name": name}
        if "::" not in name:
            raise IdlError(f"{self.path}: type '{name}' must be fully scoped (pkg::msg::Name)")
        return {"kind": "struct", "name": name}

    def parse(self, scope=()):
        while self.peek() is not None and self.peek() != "}":
            kw = self.take()
            if kw == "module":
                name = self.take()
                self.take("{")
                self.parse(scope + (name,))
                self.take("}")
                self.take(";")
            elif kw == "struct":
                name = self.take()
                self.take("{")
                fields = []
                while self.peek() != "}":
                    ftype = self.type_spec()
                    fname = self.take()
                    if self.peek() == "[":
                        self.take("[")
                        n = int(self.take())
                        self.take("]")
                        ftype = {"kind": "array", "of": ftype, "size": n}
                    self.take(";")
                    fields.append((fname, ftype))
                self.take("}")
                self.take(";")
                self.structs.append(("::".join(scope + (name,)), fields))
            elif kw == "const":
                ctype = self.take()
                cname = self.take()
                self.take("=")
                value = self.take()
                self.take(";")
                owner = "::".join(scope)
                if owner.endswith("_Constants"):
                    owner = owner[: -len("_Constants")]
                self.constants.setdefault(owner, []).append((ctype, cname, value))
            else:
                raise IdlError(f"{self.path}: unsupported IDL construct '{kw}'")


def cpp_type(t):
    if t["kind"] == "primitive":
        return PRIMITIVES[t["name"]][0]
    if t["kind"] == "struct":
        return "::" + t["name"]
    if t["kind"] == "sequence":
        return f"std::vector<{cpp_type(t['of'])}>"
    return f"std::array<{cpp_type(t['of'])}, {t['size']}>"


def ros_name(scoped):
    return scoped.replace("::", "/")


def msg_type(t):
    """The ros2msg spelling of a field type (dependencies as pkg/Name, no /msg/: docs/platform_notes.md, MCAP)."""
    if t["kind"] == "primitive":
        return PRIMITIVES[t["name"]][1]
    if t["kind"] == "struct":
        pkg, _, name = t["name"].split("::")
        return f"{pkg}/{name}"
    inner = msg_type(t["of"])
    if t["kind"] == "sequence":
        return f"{inner}[<={t['bound']}]" if t["bound"] else f"{inner}[]"
    return f"{inner}[{t['size']}]"


def struct_deps(t):
    if t["kind"] == "struct":
        return [t["name"]]
    if t["kind"] in ("sequence", "array"):
        return struct_deps(t["of"])
    return []


def c_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def write_msg_files(out_dir, files):
    """Writes Name.msg for every struct: the form rosidl_generate_interfaces() takes."""
    os.makedirs(out_dir, exist_ok=True)
    for f in files:
        with open(f, encoding="utf-8") as fh:
            p = Parser(tokenize(fh.read(), f), f)
        p.parse()
        for name, fields in p.structs:
            lines = [f"# Generated from {os.path.basename(f)} by idl_reflect.py; the IDL is the source of truth."]
            lines += [f"{c[0]} {c[1]}={c[2]}" for c in p.constants.get(name, [])]
            lines += [f"{msg_type(t)} {fn}" for fn, t in fields]
            with open(os.path.join(out_dir, name.split("::")[-1] + ".msg"), "w", encoding="utf-8") as out:
                out.write("\n".join(lines) + "\n")
    return 0


def main(argv):
    if len(argv) >= 5 and argv[1] == "--msg":
        return write_msg_files(argv[2], argv[4:])
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    out, root, files = argv[1], argv[2], argv[3:]
    structs, constants, headers = [], {}, []
    for f in files:
        with open(f, encoding="utf-8") as fh:
            p = Parser(tokenize(fh.read(), f), f)
        p.parse()
        structs += p.structs
        for k, v in p.constants.items():
            constants.setdefault(k, []).extend(v)
        rel = os.path.relpath(f, root)
        headers.append(rel[: -len(".idl")])
    lines = [
        "// Generated by idl_reflect.py from idl/ at build time. Do not edit.",
        "#pragma once",
        "#include <array>",
        "#include <cstdint>",
        "#include <string>",
        "#include <vector>",
    ]
    lines += [f'#include "{h}.h"' for h in headers]
    lines += [f'#include "{h}PubSubTypes.h"' for h in headers]
    lines += [
        "",
        "namespace bilateral_msgs_reflection {",
        "",
        "// Reflect<T>: the ROS 2 name, the ros2msg text and a field visitor of each message type.",
        "template <class T> struct Reflect;",
        "template <class T, class = void> struct IsMessage : std::false_type {};",
        "template <class T> struct IsMessage<T, std::void_t<decltype(Reflect<T>::ros_name)>> : std::true_type {};",
        "",
    ]
    for name, fields in structs:
        cons = constants.get(name, [])
        msg_lines = [f"{c[0]} {c[1]}={c[2]}" for c in cons]
        msg_lines += [f"{msg_type(t)} {f}" for f, t in fields]
        deps = []
        for _, t in fields:
            for d in struct_deps(t):
                if d not in deps:
                    deps.append(d)
        lines.append(f"template <> struct Reflect<::{name}> {{")
        lines.append(f"  using PubSubType = ::{name}PubSubType;")
        lines.append(f"  static constexpr const char* ros_name = {c_string(ros_name(name))};")
        lines.append(f"  static constexpr const char* msg_text = {c_string(chr(10).join(msg_lines) + chr(10))};")
        lines.append("  // Direct dependencies, as ROS 2 names, for building full schemas.")
        dep_list = ", ".join(c_string(ros_name(d)) for d in deps)
        lines.append(f"  static std::vector<std::string> dependencies() {{ return {{{dep_list}}}; }}")
        lines.append("  template <class S, class V> static void for_each_field(S& s, V&& v) {")
        for f, t in fields:
            lines.append(f"    v({c_string(f)}, s.{f}());")
        if not fields:
            lines.append("    (void)s; (void)v;")
        lines.append("  }")
        lines.append("};")
        lines.append("")
    lines.append("// Calls f(TypeTag<T>{}) for every message type generated from idl/.")
    lines.append("template <class T> struct TypeTag { using type = T; };")
    lines.append("template <class F> void for_each_message_type(F&& f) {")
    for name, _ in structs:
        lines.append(f"  f(TypeTag<::{name}>{{}});")
    lines.append("}")
    lines.append("")
    lines.append("}  // namespace bilateral_msgs_reflection")
    tmp = out + ".tmp"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except IdlError as e:
        print(f"idl_reflect: error: {e}", file=sys.stderr)
        sys.exit(1)
