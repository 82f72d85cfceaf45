"""Parse PDDL text into the model in one pass: a lark LALR parser with an inline Transformer.

The transformer runs as the parser reduces, so no parse tree is kept and deep nesting costs
no recursion. Syntax errors become `ParseError` with FILE:LINE:COL, the line and a caret.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import os
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any, cast

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from ..errors import InputError, ParseError
from ..storage.cache import private_folder
from ..storage.files import decode_utf8, read_bounded
from .bounds import MAX_INPUT_BYTES, check_nesting, context_line, end_position, shown
from .model import (
    Action,
    And,
    Atom,
    Derived,
    Domain,
    Equals,
    Exists,
    Forall,
    Function,
    FunctionTerm,
    Imply,
    Increase,
    Metric,
    Not,
    NumericFact,
    Or,
    PlanStep,
    Pos,
    Predicate,
    Problem,
    Requirement,
    TypedName,
    When,
)


def _pos(token: Token) -> Pos:
    return Pos(token.line or 0, token.column or 0)


def _number(token: Token) -> int | float:
    return float(token) if "." in token else int(token)


@v_args(inline=True)
class _Builder(Transformer[Token, Any]):
    @staticmethod
    def _error(message: str, token: Token | None) -> InputError:
        # The source is filled in by _parse: one parser (and builder) serves every file.
        return ParseError(message, "", (token and token.line) or 0, (token and token.column) or 0)

    # ------------------------------------------------------------ typed lists
    def typed_list(self, *items: Any) -> Any:
        result: list[TypedName] = []
        pending: list[Token] = []
        dash: Token | None = None
        for item in items:
            if isinstance(item, Token) and item.type == "DASH":
                dash = item
            elif isinstance(item, tuple):  # the type after a dash
                if not pending:
                    raise self._error(f"'- {item[0]}' follows no name", dash)
                result.extend(TypedName(t.lower(), item[0], _pos(t)) for t in pending)
                pending = []
            else:
                pending.append(item)
        result.extend(TypedName(t.lower(), "object", _pos(t)) for t in pending)
        return tuple(result)

    def type_spec(self, name: Any) -> Any:
        return name.lower(), name

    def either_type(self, *names: Any) -> Any:
        # `(either a b)` is kept as its canonical text; the checker resolves it.
        return "(either " + " ".join(n.lower() for n in names) + ")", names[0]

    # ------------------------------------------------------------ domain
    def requirements(self, *reqs: Any) -> Any:
        return ("requirements", tuple(Requirement(r.lower(), _pos(r)) for r in reqs))

    def types(self, names: Any) -> Any:
        return ("types", names)

    def constants(self, names: Any) -> Any:
        return ("constants", names)

    def predicate_decl(self, name: Any, params: Any) -> Any:
        return Predicate(name.lower(), params, _pos(name))

    def predicates(self, *decls: Any) -> Any:
        return ("predicates", decls)

    def functions(self, keyword: Any, *items: Any) -> Any:
        # Read flat like a typed list: `(f ?x) (g) - number`; an untyped function is numeric.
        result: list[Function] = []
        pending: list[Any] = []
        dash: Token = keyword
        for item in items:
            if isinstance(item, Token):
                dash = item
            elif isinstance(item, tuple):
                if not pending:
                    raise self._error(f"'- {item[0]}' follows no function", dash)
                result.extend(Function(p.name, p.parameters, item[0], p.pos) for p in pending)
                pending = []
            else:
                pending.append(item)
        result.extend(Function(p.name, p.parameters, "number", p.pos) for p in pending)
        return ("functions", tuple(result))

    def derived(self, keyword: Any, predicate: Any, formula: Any) -> Any:
        return ("derived", (Derived(predicate, formula, _pos(keyword)),))

    def parameters(self, params: Any) -> Any:
        return ("parameters", params)

    def precondition(self, formula: Any) -> Any:
        return ("precondition", formula)

    def effect(self, formula: Any) -> Any:
        return ("effect", formula)

    def action(self, name: Any, *parts: Any) -> Any:
        fields: dict[str, Any] = {"parameters": (), "precondition": And(()), "effect": And(())}
        for kind, value in parts:
            fields[kind] = value
        return ("action", Action(name.lower(), pos=_pos(name), **fields))

    def domain(self, name: Any, *sections: Any) -> Any:
        collected: dict[str, list[Any]] = {
            "requirements": [],
            "types": [],
            "constants": [],
            "predicates": [],
            "action": [],
            "functions": [],
            "derived": [],
        }
        for kind, value in sections:
            if kind == "action":
                collected["action"].append(value)
            else:
                collected[kind].extend(value)
        return Domain(
            name.lower(),
            tuple(collected["requirements"]),
            tuple(collected["types"]),
            tuple(collected["constants"]),
            tuple(collected["predicates"]),
            tuple(collected["action"]),
            _pos(name),
            functions=tuple(collected["functions"]),
            derived=tuple(collected["derived"]),
        )

    # ------------------------------------------------------------ problem
    def problem_domain(self, name: Any) -> Any:
        return ("domain", (name.lower(), _pos(name)))

    def objects(self, names: Any) -> Any:
        return ("objects", names)

    def init(self, *elements: Any) -> Any:
        return ("init", elements)

    def numeric_fact(self, sign: Any, function: Any, value: Any) -> Any:
        return NumericFact(function, _number(value), _pos(sign))

    def goal(self, formula: Any) -> Any:
        return ("goal", formula)

    def metric(self, direction: Any, expression: Any) -> Any:
        return ("metric", Metric(direction.lower(), expression, _pos(direction)))

    def problem(self, name: Any, *sections: Any) -> Any:
        collected: dict[str, list[Any]] = {
            "requirements": [],
            "objects": [],
            "init": [],
            "goal": [],
            "domain": [],
            "metric": [],
        }
        for kind, value in sections:
            if kind in ("goal", "domain", "metric"):
                collected[kind].append(value)
            else:
                collected[kind].extend(value)
        if not collected["domain"]:
            raise self._error("problem has no (:domain ...) section", name)
        if not collected["goal"]:
            raise self._error("problem has no (:goal ...) section", name)
        domain_name, domain_pos = collected["domain"][0]
        init = collected["init"]
        return Problem(
            name.lower(),
            domain_name,
            tuple(collected["requirements"]),
            tuple(collected["objects"]),
            tuple(a for a in init if isinstance(a, Atom)),
            collected["goal"][0],
            _pos(name),
            domain_pos,
            numeric_init=tuple(f for f in init if isinstance(f, NumericFact)),
            metric=collected["metric"][0] if collected["metric"] else None,
        )

    # ------------------------------------------------------------ formulas
    def atom(self, name: Any, *terms: Any) -> Any:
        return Atom(
            name.lower(),
            tuple([t.lower() for t in terms]),
            _pos(name),
            tuple([Pos(t.line, t.column) for t in terms]),
        )

    def conjunction(self, keyword: Any, *parts: Any) -> Any:
        # Nested conjunctions are flattened here, so deep (and (and ...)) stays shallow.
        flat: list[Any] = []
        for part in parts:
            flat.extend(part.parts if isinstance(part, And) else (part,))
        return And(tuple(flat), _pos(keyword))

    def empty(self) -> Any:
        return And(())

    def disjunction(self, keyword: Any, *parts: Any) -> Any:
        return Or(parts, _pos(keyword))

    def negation(self, keyword: Any, formula: Any) -> Any:
        return Not(formula, _pos(keyword))

    def implication(self, keyword: Any, condition: Any, consequence: Any) -> Any:
        return Imply(condition, consequence, _pos(keyword))

    def exists(self, keyword: Any, variables: Any, formula: Any) -> Any:
        return Exists(variables, formula, _pos(keyword))

    def forall(self, keyword: Any, variables: Any, formula: Any) -> Any:
        return Forall(variables, formula, _pos(keyword))

    def when(self, keyword: Any, condition: Any, effect: Any) -> Any:
        return When(condition, effect, _pos(keyword))

    def increase(self, keyword: Any, function: Any, value: Any) -> Any:
        return Increase(function, value, _pos(keyword))

    def number(self, token: Any) -> Any:
        return _number(token)

    def function_term(self, name: Any, *terms: Any) -> Any:
        return FunctionTerm(
            name.lower(), tuple(t.lower() for t in terms), _pos(name), tuple(_pos(t) for t in terms)
        )

    def equality(self, sign: Any, left: Any, right: Any) -> Any:
        return Equals(left.lower(), right.lower(), _pos(sign), (_pos(left), _pos(right)))

    # ------------------------------------------------------------ plans
    def plan_step(self, name: Any, *args: Any) -> Any:
        return PlanStep(name.lower(), tuple(a.lower() for a in args), _pos(name))

    def plan(self, *steps: Any) -> Any:
        return steps


with open(os.path.join(os.path.dirname(__file__), "grammar.lark"), encoding="utf-8") as _file:
    _GRAMMAR = _file.read()  # a plain file beside the module: no importlib.resources to import

# Shown instead of lark's terminal names in "expected ..." messages.
_TERMINAL_TEXT = {
    "LPAR": "'('",
    "RPAR": "')'",
    "NAME": "a name",
    "VARIABLE": "a ?variable",
    "REQUIREMENT": "a :requirement",
    "DASH": "'-'",
    "EQUALS": "'='",
    "NUMBER": "a number",
    "OPTIMIZATION": "'minimize' or 'maximize'",
    "$END": "end of file",
}


def _table_cache(start: str) -> str | bool:
    """Where lark keeps the LALR tables between runs (building them is most of start-up).

    A private folder in the user's cache (mode 0700), never the shared temp dir: lark
    unpickles the file it finds there, and anyone can plant a file in /tmp. False (no cache)
    when there is no such folder of this user's.
    """
    folder = private_folder()
    if folder is None:
        return False
    digest = hashlib.sha256(_GRAMMAR.encode()).hexdigest()[:16]
    return os.path.join(
        folder, f"lark-{start}-{digest}-py{sys.version_info[0]}{sys.version_info[1]}.pickle"
    )


@functools.cache
def _parser(start: str) -> Lark:
    return Lark(
        _GRAMMAR,
        parser="lalr",
        start=start,
        maybe_placeholders=False,
        transformer=_Builder(),
        cache=_table_cache(start),
    )


def _describe(terminals: Iterable[str]) -> str:
    names: list[str] = []
    for t in sorted(terminals):
        if t in _TERMINAL_TEXT:
            names.append(_TERMINAL_TEXT[t])
            continue
        try:
            pattern = _parser("start").get_terminal(t).pattern
        except KeyError:  # lark's own end marker
            names.append("end of file")
            continue
        names.append(f"'{pattern.value}'" if pattern.type == "str" else t)
    names = sorted(set(names))
    return names[0] if len(names) == 1 else "one of " + ", ".join(names)


def _syntax_error(err: UnexpectedInput, text: str, source: str) -> ParseError:
    if isinstance(err, UnexpectedEOF):
        line, column = end_position(text)
        message = f"unexpected end of file, expected {_describe(err.expected)}"
    elif isinstance(err, UnexpectedToken):
        line, column = err.line, err.column
        found = "end of file" if err.token.type == "$END" else repr(shown(str(err.token)))
        if err.token.type == "$END":
            line, column = end_position(text)
        # LALR's merged states over-report what was expected; ask the parser what it accepts.
        accepted: set[str] | None = (
            err.interactive_parser.accepts()  # type: ignore[no-untyped-call]
            if err.interactive_parser
            else None
        )
        expected = accepted or err.expected
        message = f"unexpected {found}, expected {_describe(expected)}"
    else:
        assert isinstance(err, UnexpectedCharacters)
        line, column = err.line, err.column
        char = text[err.pos_in_stream or 0]
        message = f"unexpected character {char!r}"
    return ParseError(message, source, line, column, context_line(text, line, column))


def _parse(text: str, source: str, start: str) -> Any:
    check_nesting(text, source)
    try:
        result = _parser(start).parse(text)
    except UnexpectedInput as err:
        raise _syntax_error(err, text, source) from None
    except InputError as err:
        err.source = source
        err.context = context_line(text, err.line, err.column)
        raise
    if isinstance(result, (Domain, Problem)):
        result = dataclasses.replace(result, source=source, comments=_comments(text))
    return result


def _comments(text: str) -> tuple[tuple[int, str], ...]:
    """(line, text) of every comment, for the writer. No PDDL token holds a ';', so every
    ';' starts a comment."""
    return tuple(
        (number, line[line.index(";") :].rstrip())
        for number, line in enumerate(text.split("\n"), 1)
        if ";" in line
    )


def parse_pddl(text: str, source: str = "<string>") -> Domain | Problem:
    """Parse a domain or a problem, whichever the text defines."""
    return cast("Domain | Problem", _parse(text, source, "start"))


def parse_plan(text: str, source: str = "<string>") -> tuple[PlanStep, ...]:
    """Parse a plan file: one `(action arg ...)` a line; `;` comments (such as the cost line)."""
    return cast("tuple[PlanStep, ...]", _parse(text, source, "plan"))


def read_text(path: str | Path) -> str:
    """Read an input file as UTF-8, turning OS and encoding failures into InputError."""
    try:  # read no more than the limit, whatever the file is
        data = read_bounded(path, MAX_INPUT_BYTES)
    except OSError as err:
        raise InputError(f"cannot read file: {err.strerror or err}", str(path)) from None
    return decode_utf8(data, str(path))
