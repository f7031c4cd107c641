"""The generated Python module, translated to C for the system compiler.

The Python text stays the product surface (readable, commented, the thing a
user debugs); the C text is derived from it statement by statement, with the
same operations in the same order, so both compute the same numbers. The
translation reads the Python with `ast` and knows exactly the subset that
hydronet's code generator writes: float assignments, `for i in range(N)`
loops over arrays, the Newton loops of algebraic loops (``for ... else:
raise``), conditional expressions and if statements, the `math` functions, min/max/abs, `%`
with Python's sign rule, and the table lookups `np.interp` / `np.searchsorted`.
Anything else raises `Untranslatable`, and the caller falls back to numba.

Each model function becomes

    int derivatives(double t, const double *x, const double *p, double *w, double *out)

(likewise ``jacobian``, whose ``out`` is the dense n x n matrix row by row,
and ``outputs``); it returns 0, or 1 where the Python text raises (a Newton
loop that did not converge).
"""
from __future__ import annotations

import ast

FUNCTIONS = ("derivatives", "jacobian", "outputs")

_MATH = {"sqrt", "exp", "log", "log10", "log2", "sin", "cos", "tan", "asin", "acos", "atan",
         "atan2", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "floor", "ceil",
         "copysign", "fabs", "hypot", "expm1", "log1p", "erf", "erfc", "fmod"}
_CONSTANTS = {"pi": "M_PI", "e": "M_E", "inf": "INFINITY", "nan": "NAN", "tau": "(2.0 * M_PI)"}
_C_RESERVED = {"auto", "break", "case", "char", "const", "continue", "default", "do", "double",
               "else", "enum", "extern", "float", "for", "goto", "if", "inline", "int", "long",
               "register", "restrict", "return", "short", "signed", "sizeof", "static",
               "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while",
               "out", "status"} | _MATH | {"fmin", "fmax", "pow", "y0", "y1", "yn", "j0", "j1",
                                           "jn", "gamma", "lgamma", "round", "trunc", "exp2"}
_C_RESERVED |= {"hn_mod", "hn_min", "hn_max", "hn_interp", "hn_searchsorted_right"}  # PRELUDE

PRELUDE = r"""/* Translated by hydronet from the generated Python module (same operations,
   same order); the Python text is the one to read. */
#include <math.h>
#include <string.h>

__attribute__((unused)) static double hn_mod(double a, double b) { return a - b * floor(a / b); }  /* Python's a % b */
/* Python's min(a, b) and max(a, b), NaN and signed zeros included; inline, where libm's
   fmin and fmax were calls that took 30 % of the seed bench's derivatives */
__attribute__((unused)) static inline double hn_min(double a, double b) { return b < a ? b : a; }
__attribute__((unused)) static inline double hn_max(double a, double b) { return b > a ? b : a; }

__attribute__((unused)) static double hn_interp(double x, const double *xs, const double *ys, int n)
{   /* np.interp: linear, clamped at both ends */
    if (x <= xs[0]) return ys[0];
    if (x >= xs[n - 1]) return ys[n - 1];
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) { int mid = (lo + hi) / 2; if (xs[mid] <= x) lo = mid; else hi = mid; }
    return ys[lo] + (ys[hi] - ys[lo]) * (x - xs[lo]) / (xs[hi] - xs[lo]);
}

__attribute__((unused)) static int hn_searchsorted_right(const double *xs, int n, double x)
{   /* np.searchsorted(xs, x, side='right'): how many xs are <= x */
    int lo = 0, hi = n;
    while (lo < hi) { int mid = (lo + hi) / 2; if (xs[mid] <= x) lo = mid + 1; else hi = mid; }
    return lo;
}
"""


class Untranslatable(Exception):
    """The Python text uses something the C translation does not know."""


def translate(source: str, state_count: int) -> dict:
    """{function name: C translation unit}: each unit holds the helpers, the
    tables and one model function, so the compiler can build them in parallel."""
    tree = ast.parse(source)
    header = [PRELUDE]
    arrays: dict = {}          # module-level table name -> length
    for node in tree.body:
        if isinstance(node, ast.Assign) and _is_call(node.value, "np", "array"):
            name = _target_name(node)
            values = ast.literal_eval(node.value.args[0])
            arrays[name] = len(values)
            header.append(f"static const double {name}[{len(values)}] = "
                          f"{{{', '.join(_float(v) for v in values)}}};")
    units = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name in FUNCTIONS:
            function = _Function(node, state_count, arrays)
            units[node.name] = "\n".join(header + function.translate())
    missing = [name for name in FUNCTIONS if name not in units]
    if missing:
        raise Untranslatable(f"the module has no function {missing[0]}")
    return {name: text + "\n" for name, text in units.items()}


def _is_call(node, module, name) -> bool:
    return (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
            and isinstance(node.func.value, ast.Name) and node.func.value.id == module
            and node.func.attr == name)


def _target_name(node: ast.Assign) -> str:
    if len(node.targets) != 1 or not isinstance(node.targets[0], ast.Name):
        raise Untranslatable(ast.unparse(node))
    return node.targets[0].id


def _float(value) -> str:
    text = repr(float(value))
    if text in ("inf", "-inf", "nan"):
        return {"inf": "INFINITY", "-inf": "(-INFINITY)", "nan": "NAN"}[text]
    return text if any(c in text for c in ".e") else text + ".0"


class _Function:
    def __init__(self, node: ast.FunctionDef, state_count: int, tables: dict):
        self.node = node
        self.n = state_count
        self.tables = tables
        self.output = {"derivatives": "dx", "jacobian": "jac", "outputs": "y"}[node.name]
        self.scalars: set = set()
        self.integers: set = {"i", "iteration"}
        self.arrays: dict = {}       # local name -> (C type, length, initialiser or None)
        self.flags = 0
        self.loop_flags: list = []   # innermost for-else flag, or None

    def name(self, identifier: str) -> str:
        if identifier == self.output:
            return "out"
        return f"v_{identifier}" if identifier in _C_RESERVED else identifier

    def translate(self) -> list[str]:
        body = []
        for statement in self.node.body:
            body += self.statement(statement, "    ")
        declarations = []
        for name in sorted(self.integers):
            declarations.append(f"    int {name} = 0;")
        for name, (kind, length, values) in sorted(self.arrays.items()):
            if values is None:
                declarations.append(f"    {kind} {self.name(name)}[{length}];")
            else:
                declarations.append(f"    {kind} {self.name(name)}[{length}] = {{{values}}};")
        for name in sorted(self.scalars - set(self.arrays) - self.integers - {self.output}):
            declarations.append(f"    double {self.name(name)} = 0.0;")
        signature = (f"int {self.node.name}(double t, const double *x, const double *p, "
                     f"double *w, double *out)")
        return ["", signature, "{"] + declarations + body + ["}"]

    # ------------------------------------------------------------ statements
    def statement(self, node, indent: str) -> list[str]:
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
            return []  # the docstring
        if isinstance(node, ast.Assign):
            return self.assign(node, indent)
        if isinstance(node, ast.For):
            return self.loop(node, indent)
        if isinstance(node, ast.If):
            lines = [f"{indent}if ({self.expression(node.test)}) {{"]
            for item in node.body:
                lines += self.statement(item, indent + "    ")
            if node.orelse:
                lines.append(f"{indent}}} else {{")
                for item in node.orelse:
                    lines += self.statement(item, indent + "    ")
            return lines + [f"{indent}}}"]
        if isinstance(node, ast.Break):
            flag = self.loop_flags[-1] if self.loop_flags else None
            return [f"{indent}{{ {flag} = 1; break; }}" if flag else f"{indent}break;"]
        if isinstance(node, ast.Raise):
            return [f"{indent}return 1;"]
        if isinstance(node, ast.Return):
            return [f"{indent}return 0;"]
        raise Untranslatable(ast.unparse(node))

    def assign(self, node: ast.Assign, indent: str) -> list[str]:
        if len(node.targets) != 1:
            raise Untranslatable(ast.unparse(node))
        target, value = node.targets[0], node.value
        if isinstance(target, ast.Name):
            name = target.id
            if name == self.output:      # dx = np.empty(n), jac = np.zeros((n, n)), y = ...
                if name == "jac":
                    return [f"{indent}memset(out, 0, sizeof(double) * {self.n * self.n});"]
                return []
            if _is_call(value, "np", "empty"):
                length = value.args[0]
                if not isinstance(length, ast.Constant):
                    raise Untranslatable(ast.unparse(node))
                self.arrays[name] = ("double", length.value, None)
                return []
            if _is_call(value, "np", "array"):
                items = value.args[0]
                if not isinstance(items, ast.Tuple):
                    raise Untranslatable(ast.unparse(node))
                self.arrays[name] = ("double", len(items.elts), None)
                return [f"{indent}{self.name(name)}[{k}] = {self.expression(item)};"
                        for k, item in enumerate(items.elts)]
            if isinstance(value, ast.Tuple):   # slot numbers of an array's elements
                numbers = ast.literal_eval(value)
                self.arrays[name] = ("static const int", len(numbers),
                                     ", ".join(str(int(k)) for k in numbers))
                return []
            self.scalars.add(name)
            return [f"{indent}{self.name(name)} = {self.expression(value)};"]
        if isinstance(target, ast.Subscript):
            return [f"{indent}{self.subscript(target)} = {self.expression(value)};"]
        raise Untranslatable(ast.unparse(node))

    def loop(self, node: ast.For, indent: str) -> list[str]:
        call = node.iter
        if not (isinstance(node.target, ast.Name) and isinstance(call, ast.Call)
                and isinstance(call.func, ast.Name) and call.func.id == "range"
                and len(call.args) == 1):
            raise Untranslatable(ast.unparse(node))
        variable = node.target.id
        self.integers.add(variable)
        lines = []
        flag = None
        if node.orelse:
            self.flags += 1
            flag = f"finished_{self.flags}"
            self.integers.add(flag)
            lines.append(f"{indent}{flag} = 0;")
        self.loop_flags.append(flag)
        bound = self.expression(call.args[0], integer=True)
        lines.append(f"{indent}for ({variable} = 0; {variable} < {bound}; "
                     f"++{variable}) {{")
        for item in node.body:
            lines += self.statement(item, indent + "    ")
        lines.append(f"{indent}}}")
        self.loop_flags.pop()
        if node.orelse:
            lines.append(f"{indent}if (!{flag}) {{")
            for item in node.orelse:
                lines += self.statement(item, indent + "    ")
            lines.append(f"{indent}}}")
        return lines

    # ----------------------------------------------------------- expressions
    def subscript(self, node: ast.Subscript) -> str:
        if not isinstance(node.value, ast.Name):
            raise Untranslatable(ast.unparse(node))
        array = node.value.id
        index = node.slice
        if isinstance(index, ast.Tuple):
            if array != "jac" or len(index.elts) != 2:
                raise Untranslatable(ast.unparse(node))
            row, column = (self.index(e) for e in index.elts)
            return f"out[({row}) * {self.n} + ({column})]"
        return f"{self.name(array)}[{self.index(index)}]"

    def index(self, node) -> str:
        if isinstance(node, ast.Constant) and isinstance(node.value, int):
            return str(node.value)
        return f"(int)({self.expression(node, integer=True)})"

    def expression(self, node, integer: bool = False) -> str:
        e = self.expression
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool):
                return "1" if node.value else "0"
            if isinstance(node.value, int):
                return str(node.value) if integer else _float(node.value)
            if isinstance(node.value, float):
                return _float(node.value)
            raise Untranslatable(ast.unparse(node))
        if isinstance(node, ast.Name):
            if node.id in ("t", "i", "iteration"):
                return node.id
            return self.name(node.id)
        if isinstance(node, ast.Subscript):
            return self.subscript(node)
        if isinstance(node, ast.BinOp):
            left, right = e(node.left, integer), e(node.right, integer)
            operators = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/"}
            if type(node.op) in operators:
                return f"({left} {operators[type(node.op)]} {right})"
            if isinstance(node.op, ast.Pow):
                return f"pow({left}, {right})"
            if isinstance(node.op, ast.Mod):
                return f"hn_mod({left}, {right})"
            raise Untranslatable(ast.unparse(node))
        if isinstance(node, ast.UnaryOp):
            operand = e(node.operand, integer)
            if isinstance(node.op, ast.USub):
                return f"(-{operand})"
            if isinstance(node.op, ast.UAdd):
                return operand
            if isinstance(node.op, ast.Not):
                return f"(!{operand})"
            raise Untranslatable(ast.unparse(node))
        if isinstance(node, ast.BoolOp):
            joiner = " && " if isinstance(node.op, ast.And) else " || "
            return "(" + joiner.join(e(v) for v in node.values) + ")"
        if isinstance(node, ast.Compare):
            operators = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "==",
                         ast.NotEq: "!="}
            parts, left = [], node.left
            for op, right in zip(node.ops, node.comparators):
                if type(op) not in operators:
                    raise Untranslatable(ast.unparse(node))
                parts.append(f"({e(left)} {operators[type(op)]} {e(right)})")
                left = right
            return "(" + " && ".join(parts) + ")"
        if isinstance(node, ast.IfExp):
            return f"({e(node.test)} ? {e(node.body)} : {e(node.orelse)})"
        if isinstance(node, ast.Attribute):
            if isinstance(node.value, ast.Name) and node.value.id == "math" \
                    and node.attr in _CONSTANTS:
                return _CONSTANTS[node.attr]
            raise Untranslatable(ast.unparse(node))
        if isinstance(node, ast.Call):
            return self.call(node)
        raise Untranslatable(ast.unparse(node))

    def call(self, node: ast.Call) -> str:
        e = self.expression
        function = node.func
        arguments = [e(a) for a in node.args]
        if isinstance(function, ast.Attribute) and isinstance(function.value, ast.Name):
            module, name = function.value.id, function.attr
            if module == "math" and name in _MATH:
                return f"{name}({', '.join(arguments)})"
            if module == "np" and name == "interp" and len(node.args) == 3:
                table = node.args[1]
                if isinstance(table, ast.Name) and table.id in self.tables:
                    return (f"hn_interp({arguments[0]}, {table.id}, {node.args[2].id}, "
                            f"{self.tables[table.id]})")
            if module == "np" and name == "searchsorted" and len(node.args) == 2:
                table = node.args[0]
                side = {k.arg: k.value for k in node.keywords}.get("side")
                if isinstance(table, ast.Name) and table.id in self.tables and \
                        isinstance(side, ast.Constant) and side.value == "right":
                    return (f"hn_searchsorted_right({table.id}, {self.tables[table.id]}, "
                            f"{arguments[1]})")
            raise Untranslatable(ast.unparse(node))
        if isinstance(function, ast.Name) and not node.keywords:
            if function.id == "abs" and len(arguments) == 1:
                return f"fabs({arguments[0]})"
            if function.id in ("min", "max") and len(arguments) >= 2:
                c_name = "hn_min" if function.id == "min" else "hn_max"
                text = arguments[0]
                for argument in arguments[1:]:
                    text = f"{c_name}({text}, {argument})"
                return text
            if function.id == "float" and len(node.args) == 1 and \
                    isinstance(node.args[0], ast.Constant):
                return _float(float(node.args[0].value))
        raise Untranslatable(ast.unparse(node))
