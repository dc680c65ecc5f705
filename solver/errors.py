"""The error tree of the solver, and the one place that turns an error into a message.

    SolverError                      anything the solver raises on purpose
    ├── ProblemError(file, field, reason)   a malformed problem file (CLI exit status 2)
    ├── ExpressionError(text, offset, reason)  text the safe parser refuses
    │   └── AnswerParseError             the same, for a student's answer
    ├── DegenerateGeometry(code, *params)    a zero vector, a collinear face, a 0/0 formula
    └── ImpreciseValue                   a decimal that cannot be computed to the digits shown

A degenerate quantity inside a solution is not an exception: the solver records it
as :class:`solver.derivation.Undefined` with the reason, and carries on.
"""

from __future__ import annotations


class SolverError(Exception):
    """Base of every error the solver raises on purpose."""


class ProblemError(SolverError):
    """A problem file that cannot be loaded: names the file, the field and the reason."""

    def __init__(self, file: str, field: str, reason: str):
        self.file, self.field, self.reason = file, field, reason
        super().__init__(f"{file}: {field}: {reason}" if field else f"{file}: {reason}")


class ExpressionError(SolverError):
    """Text refused by the safe expression parser; ``offset`` points into ``text``."""

    def __init__(self, text: str, offset: int, reason: str):
        self.text, self.offset, self.reason = text, offset, reason
        super().__init__(f"{reason} (at character {offset + 1})")

    def pointer(self, width: int = 60) -> str:
        """Two lines: the text around the offending character and a caret under it."""
        start = max(0, self.offset - width // 2)
        shown = self.text[start:start + width]
        shown = "".join(c if c.isprintable() else "?" for c in shown)
        return f"{shown}\n{' ' * (self.offset - start)}^"


class ImpreciseValue(SolverError):
    """A number whose decimal value cannot be computed to the digits asked (numeric.to_float)."""


class AnswerParseError(ExpressionError):
    """A student's answer that is not a valid expression (graded *invalid*, not wrong)."""


class DegenerateGeometry(SolverError):
    """A geometric quantity is undefined: a zero vector, a collinear face, a 0/0.

    ``code`` keys the vi/en wording of the reason (solver.report.wording.REASONS).
    """

    def __init__(self, code: str, *params):
        self.code, self.params = code, params
        super().__init__(code)

    @property
    def reason(self) -> str:
        from .report.wording import reason_text
        from .derivation import Undefined
        return reason_text(Undefined(self.code, self.params), "en")


def user_message(err: BaseException) -> str:
    """The message a user sees for ``err`` (no traceback)."""
    if isinstance(err, ProblemError):
        return f"error: {err}"
    if isinstance(err, ExpressionError):
        return f"error: {err}\n{err.pointer()}"
    if isinstance(err, SolverError):
        return f"error: {err}"
    return f"internal error: {type(err).__name__}: {err}"
