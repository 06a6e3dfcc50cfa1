#!/usr/bin/env python3
"""Checks that the ROS 2 interface package (idl/ros2/curvetrack_msgs) says what idl/ says.

    ros2_interfaces.py IDL_DIR PACKAGE_DIR [DEPENDENCIES_DIR]
        exit 0 if they agree, else 1 and one line per difference

For every struct of module curvetrack_msgs::msg in IDL_DIR/*.idl except Header (ROS 2's
std_msgs/Header stands for it) there must be PACKAGE_DIR/msg/<Struct>.msg with the same fields
in the same order, of the same types (double = float64, sequence<T> = T[], T x[N] = T[N] x,
Header = std_msgs/Header, builtin_interfaces::msg::Time = builtin_interfaces/Time), and the
constants of the IDL module <Struct>_Constants (rosidl's convention) as .msg constants of the same
type and value. No other .msg may exist; CMakeLists.txt's rosidl_generate_interfaces and
package.xml must name them and the packages they use. Names must follow rosidl's rules, which
this machine cannot run. DEPENDENCIES_DIR/<package>/msg/<Type>.msg (idl/ros2/dependencies: the
text of the ROS 2 types that the recorder's ros2msg schemas carry) must be the EXTERNAL types below,
field for field, and nothing else. Written against the IDL subset of idl/ (modules, @final structs,
consts, sequences, arrays): anything else is reported, not skipped.
"""
import os
import re
import sys

PRIMITIVE_TO_MSG = {
    "boolean": "bool", "octet": "byte", "char": "char",
    "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16",
    "int32": "int32", "uint32": "uint32", "int64": "int64", "uint64": "uint64",
    "float": "float32", "double": "float64", "string": "string",
}
PACKAGE = "curvetrack_msgs"
# Types of other ROS 2 packages that stand for IDL structs; their ROS 2 definitions (which the IDL
# struct must match field for field, so that the wire layout is the same).
EXTERNAL = {
    "curvetrack_msgs::msg::Header": ("std_msgs/Header", [("stamp", "builtin_interfaces/Time"), ("frame_id", "string")]),
    "builtin_interfaces::msg::Time": ("builtin_interfaces/Time", [("sec", "int32"), ("nanosec", "uint32")]),
}
FIELD_NAME = re.compile(r"^(?!.*__)(?!.*_$)[a-z][a-z0-9_]*$")
TYPE_NAME = re.compile(r"^[A-Z][A-Za-z0-9]*$")
CONSTANT_NAME = re.compile(r"^[A-Z](?:[A-Z0-9_]*[A-Z0-9])?$")


class IdlError(Exception):
    pass


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def idl_tokens(text, source):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    tokens = []
    for number, line in enumerate(text.split("\n"), 1):
        line = line.split("//", 1)[0]
        if line.strip().startswith("#"):
            continue
        for tok in re.findall(r"::|[A-Za-z_][A-Za-z0-9_]*|-?[0-9][0-9.eE+-]*|@|[{}<>;,\[\]=()]|\S", line):
            tokens.append((tok, number))
    return tokens


def parse_idl(text, source):
    """-> (structs: {qualified name: [(field, type)]}, constants: {module: [(name, type, value)]}).
    A field type is ("prim", name) | ("struct", qualified) | ("seq", type, bound) | ("array", type, n)."""
    tokens = idl_tokens(text, source)
    pos = [0]
    structs, constants = {}, {}

    def peek():
        return tokens[pos[0]][0] if pos[0] < len(tokens) else None

    def take(expected=None):
        if pos[0] >= len(tokens):
            raise IdlError(f"{source}: unexpected end of file")
        tok, line = tokens[pos[0]]
        if expected is not None and tok != expected:
            raise IdlError(f"{source}:{line}: expected '{expected}', got '{tok}'")
        pos[0] += 1
        return tok

    def line():
        return tokens[min(pos[0], len(tokens) - 1)][1]

    def scoped():
        name = take()
        while peek() == "::":
            take("::")
            name += "::" + take()
        return name

    def type_spec(scope):
        if peek() == "sequence":
            take()
            take("<")
            element = type_spec(scope)
            bound = 0
            if peek() == ",":
                take(",")
                bound = int(take())
            take(">")
            return ("seq", element, bound)
        name = scoped()
        if name == "string" and peek() == "<":
            take("<")
            bound = int(take())
            take(">")
            return ("string", bound)
        if name in PRIMITIVE_TO_MSG:
            return ("prim", name)
        if name in ("long", "short", "unsigned", "any", "wchar", "wstring", "fixed"):
            raise IdlError(f"{source}:{line()}: type '{name}' is not in the subset checked here")
        return ("struct", name if "::" in name else "::".join(scope + [name]))

    def definitions(scope):
        while peek() is not None and peek() != "}":
            tok = take()
            if tok == "@":
                take()  # annotation name: @final
                if peek() == "(":
                    while take() != ")":
                        pass
                continue
            if tok == "module":
                name = take()
                take("{")
                definitions(scope + [name])
                take("}")
                take(";")
            elif tok == "struct":
                name = take()
                qualified = "::".join(scope + [name])
                take("{")
                fields = []
                while peek() != "}":
                    t = type_spec(scope)
                    field = take()
                    if peek() == "[":
                        take("[")
                        t = ("array", t, int(take()))
                        take("]")
                    take(";")
                    fields.append((field, t))
                take("}")
                take(";")
                structs[qualified] = fields
            elif tok == "const":
                t = type_spec(scope)
                name = take()
                take("=")
                value = take()
                take(";")
                constants.setdefault("::".join(scope), []).append((name, t, value))
            else:
                raise IdlError(f"{source}:{line()}: '{tok}' is not in the subset checked here")

    definitions([])
    if peek() is not None:
        raise IdlError(f"{source}:{line()}: unexpected '{peek()}'")
    return structs, constants


def msg_of_idl_type(t):
    kind = t[0]
    if kind == "prim":
        return PRIMITIVE_TO_MSG[t[1]]
    if kind == "string":
        return f"string<={t[1]}"
    if kind == "struct":
        if t[1] in EXTERNAL:
            return EXTERNAL[t[1]][0]
        package, _, name = t[1].partition("::msg::")
        if package == PACKAGE:
            return name
        return f"{package}/{name}"
    if kind == "seq":
        return msg_of_idl_type(t[1]) + (f"[<={t[2]}]" if t[2] else "[]")
    if kind == "array":
        return msg_of_idl_type(t[1]) + f"[{t[2]}]"
    raise AssertionError(t)


def normalise_msg_type(t):
    """A .msg type as written -> the form msg_of_idl_type gives (own package without prefix)."""
    m = re.match(r"^([A-Za-z0-9_/]+)(<=\d+)?(\[(?:<=)?\d*\])?$", t)
    if not m:
        return None
    base, string_bound, array = m.group(1), m.group(2) or "", m.group(3) or ""
    if base.startswith(PACKAGE + "/"):
        base = base[len(PACKAGE) + 1:]
    if "/msg/" in base:
        base = base.replace("/msg/", "/")
    return base + string_bound + array


def parse_msg(text, source):
    """-> (fields [(name, type, line)], constants [(name, type, value, line)], errors)."""
    fields, constants, errors = [], [], []
    for number, raw in enumerate(text.split("\n"), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        m = re.match(r"^(\S+)\s+([A-Za-z0-9_]+)\s*=\s*(\S+)$", line)
        if m:
            constants.append((m.group(2), m.group(1), m.group(3), number))
            if not CONSTANT_NAME.match(m.group(2)):
                errors.append(f"{source}:{number}: constant name '{m.group(2)}' breaks rosidl's rule (UPPER_CASE)")
            continue
        m = re.match(r"^(\S+)\s+(\S+)$", line)
        if not m:
            errors.append(f"{source}:{number}: not a field or constant (defaults are not used here): '{line}'")
            continue
        t = normalise_msg_type(m.group(1))
        if t is None:
            errors.append(f"{source}:{number}: '{m.group(1)}' is not a .msg type")
            continue
        if not FIELD_NAME.match(m.group(2)):
            errors.append(f"{source}:{number}: field name '{m.group(2)}' breaks rosidl's rule (lower_snake_case)")
        fields.append((m.group(2), t, number))
    return fields, constants, errors


def same_value(a, b):
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def check(idl_dir, package_dir):
    """-> list of differences (empty if the package says what the IDL says)."""
    errors = []
    structs, constants = {}, {}
    for name in sorted(os.listdir(idl_dir)):
        if not name.endswith(".idl"):
            continue
        path = os.path.join(idl_dir, name)
        try:
            s, c = parse_idl(read(path), os.path.relpath(path))
        except IdlError as e:
            errors.append(str(e))
            continue
        structs.update(s)
        for module, cs in c.items():
            constants.setdefault(module, []).extend(cs)
    for qualified, (ros, fields) in EXTERNAL.items():
        if qualified not in structs:
            errors.append(f"{idl_dir}: no struct {qualified}")
        elif [(f, msg_of_idl_type(t)) for f, t in structs[qualified]] != fields:
            errors.append(f"{idl_dir}: {qualified} is not field for field {ros} ({fields}): the .msg files use {ros}")
    own = {q.split("::")[-1]: f for q, f in structs.items()
           if q.startswith(PACKAGE + "::msg::") and q not in EXTERNAL and q.count("::") == 2}
    for module in constants:
        owner = module.split("::")[-1]
        if not (module.startswith(PACKAGE + "::msg::") and owner.endswith("_Constants") and owner[:-10] in own):
            errors.append(f"{idl_dir}: constants in module {module}: constants go into <Struct>_Constants "
                          f"next to their struct (rosidl's convention)")

    msg_dir = os.path.join(package_dir, "msg")
    msgs = sorted(f[:-4] for f in os.listdir(msg_dir) if f.endswith(".msg")) if os.path.isdir(msg_dir) else []
    for name in sorted(set(own) - set(msgs)):
        errors.append(f"{msg_dir}: no {name}.msg for struct {PACKAGE}::msg::{name} of {idl_dir}")
    for name in sorted(set(msgs) - set(own)):
        errors.append(f"{msg_dir}/{name}.msg: no struct {PACKAGE}::msg::{name} in {idl_dir}")
    for name in sorted(set(msgs) & set(own)):
        source = os.path.join(msg_dir, name + ".msg")
        if not TYPE_NAME.match(name):
            errors.append(f"{source}: type name '{name}' breaks rosidl's rule (CamelCase)")
        fields, msg_constants, msg_errors = parse_msg(read(source), source)
        errors += msg_errors
        idl_fields = [(f, msg_of_idl_type(t)) for f, t in own[name]]
        for k in range(max(len(idl_fields), len(fields))):
            want = idl_fields[k] if k < len(idl_fields) else None
            got = fields[k] if k < len(fields) else None
            if want is None:
                errors.append(f"{source}:{got[2]}: field '{got[0]}' ({got[1]}) is not in the IDL struct")
            elif got is None:
                errors.append(f"{source}: field {k + 1} '{want[0]}' ({want[1]}) of the IDL struct is missing")
            elif (got[0], got[1]) != want:
                errors.append(f"{source}:{got[2]}: field {k + 1} is '{got[1]} {got[0]}', the IDL has '{want[1]} {want[0]}'")
        idl_constants = {c[0]: (msg_of_idl_type(c[1]), c[2])
                         for c in constants.get(f"{PACKAGE}::msg::{name}_Constants", [])}
        seen = set()
        for cname, ctype, value, number in msg_constants:
            seen.add(cname)
            if cname not in idl_constants:
                errors.append(f"{source}:{number}: constant {cname} is not in the IDL module {name}_Constants")
            elif idl_constants[cname][0] != normalise_msg_type(ctype) or not same_value(idl_constants[cname][1], value):
                errors.append(f"{source}:{number}: constant '{ctype} {cname}={value}', the IDL has "
                              f"'{idl_constants[cname][0]} {cname}={idl_constants[cname][1]}'")
        for cname in sorted(set(idl_constants) - seen):
            errors.append(f"{source}: constant {cname} of the IDL module {name}_Constants is missing")

    used_packages = {t.split("/")[0] for f in own.values() for _, t in ((x, msg_of_idl_type(y)) for x, y in f) if "/" in t}
    cmake_path = os.path.join(package_dir, "CMakeLists.txt")
    cmake = read(cmake_path) if os.path.exists(cmake_path) else ""
    call = re.search(r"rosidl_generate_interfaces\s*\((.*?)\)", cmake, flags=re.S)
    if not call:
        errors.append(f"{cmake_path}: no rosidl_generate_interfaces(...)")
    else:
        listed = re.findall(r'"msg/([A-Za-z0-9_]+)\.msg"', call.group(1))
        if sorted(listed) != msgs:
            errors.append(f"{cmake_path}: rosidl_generate_interfaces lists {sorted(listed)}, msg/ holds {msgs}")
        deps = re.search(r"DEPENDENCIES([^)]*)", call.group(1))
        missing = sorted(used_packages - set(deps.group(1).split() if deps else []))
        if missing:
            errors.append(f"{cmake_path}: rosidl_generate_interfaces lacks DEPENDENCIES {missing}")
    xml_path = os.path.join(package_dir, "package.xml")
    xml = read(xml_path) if os.path.exists(xml_path) else ""
    if f"<name>{PACKAGE}</name>" not in xml:
        errors.append(f"{xml_path}: no <name>{PACKAGE}</name>")
    for package in sorted(used_packages):
        if not re.search(rf"<(?:build_|exec_)?depend>{package}</", xml):
            errors.append(f"{xml_path}: no <depend>{package}</depend>")
    if "<member_of_group>rosidl_interface_packages</member_of_group>" not in xml:
        errors.append(f"{xml_path}: not a member of rosidl_interface_packages")
    return errors


def check_dependencies(dependencies_dir):
    """-> list of differences between DEPENDENCIES_DIR/<package>/msg/<Type>.msg (the text of the ROS 2
    types that curvetrack's ros2msg MCAP schemas carry) and the ROS 2 definitions in EXTERNAL."""
    errors = []
    wanted = {ros: fields for ros, fields in EXTERNAL.values()}
    present = set()
    for package in sorted(os.listdir(dependencies_dir)) if os.path.isdir(dependencies_dir) else []:
        msg_dir = os.path.join(dependencies_dir, package, "msg")
        for name in sorted(os.listdir(msg_dir)) if os.path.isdir(msg_dir) else []:
            if name.endswith(".msg"):
                present.add(f"{package}/{name[:-4]}")
    for ros in sorted(present - set(wanted)):
        errors.append(f"{dependencies_dir}/{ros.replace('/', '/msg/')}.msg: no IDL struct stands for {ros}")
    for ros in sorted(set(wanted) - present):
        errors.append(f"{dependencies_dir}: no {ros.replace('/', '/msg/')}.msg")
    for ros in sorted(set(wanted) & present):
        source = os.path.join(dependencies_dir, ros.replace("/", "/msg/") + ".msg")
        fields, msg_constants, msg_errors = parse_msg(read(source), source)
        errors += msg_errors
        if msg_constants:
            errors.append(f"{source}: constants {[c[0] for c in msg_constants]} are not in ROS 2's {ros}")
        got = [(f, t) for f, t, _ in fields]
        if got != wanted[ros]:
            errors.append(f"{source}: fields {got} are not ROS 2's {ros} {wanted[ros]}")
    return errors


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__.strip().split("\n")[2].strip(), file=sys.stderr)
        return 2
    errors = check(argv[1], argv[2]) + (check_dependencies(argv[3]) if len(argv) == 4 else [])
    for e in errors:
        print(e)
    if not errors:
        print(f"{argv[2]} agrees with {argv[1]}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
