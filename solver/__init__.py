"""Exact solver, worked solutions and auto-grader for the hidden-surface and shading course.

>>> from solver import parse_problem, solve
>>> p = parse_problem('''
... id = "t"
... topic = "vectors"
... title = { vi = "v", en = "v" }
... [given]
... a = [1, 1, 1]
... b = [1, 0, 0]
... ''')
>>> solve(p).value("cos")
sqrt(3)/3
"""

from .derivation import Step, Undefined
from .errors import AnswerParseError, DegenerateGeometry, ExpressionError, ProblemError, SolverError
from .expr import parse
from .problem import Problem, load_problem, parse_problem
from .solve import Solution, solve

__all__ = [
    "AnswerParseError", "DegenerateGeometry", "ExpressionError", "Problem", "ProblemError",
    "Solution", "SolverError", "Step", "Undefined", "load_problem", "parse", "parse_problem", "solve",
]
