"""What a topic declares about its answer parts, for every consumer (grader, reports).

Neutral ground between ``solver/topics`` and ``solver/grading``: a topic says which kind of
answer each of its parts takes and which other readings of the lecture a grader accepts;
the grader reads these declarations and never names a topic's part itself.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fnmatch import fnmatchcase


@dataclass(frozen=True)
class Reading:
    """Another reading of the lecture, equally right unless the problem fixes the convention.

    ``conventions`` are the overrides that give it (a re-run of the solver computes what it
    accepts); ``vi`` / ``en`` say what it means, for the feedback of an answer it explains."""
    conventions: dict = field(default_factory=dict)
    vi: str = ""
    en: str = ""
    parts: tuple = ("*",)          # the parts it concerns (shell patterns: "faces.*.status")

    def concerns(self, part: str) -> bool:
        return any(fnmatchcase(part, p) for p in self.parts)

    def applies_to(self, problem) -> bool:
        """Not when the problem file sets any of these conventions itself."""
        fixed = problem.raw.get("conventions", {}) if isinstance(problem.raw, dict) else {}
        fixed = fixed if isinstance(fixed, dict) else {}
        return not any(k in fixed for k in self.conventions) and \
            any(problem.conventions.get(k) != v for k, v in self.conventions.items())
