"""The outcome of auditing one claim, as written to the report."""
from __future__ import annotations

from dataclasses import asdict, dataclass, field

VERDICTS = ("confirmed", "confirmed_numerically", "confirmed_up_to", "discrepancy", "unverifiable", "error")
# how a counterexample's values are shown: a derived quantity against the published one, or the two sides
# of the published equation evaluated on the model (the printed slip may sit on either side)
CX_LABELS = {"model": "derived value", "published": "published value",
             "left": "left side, on the model", "right": "right side, on the model"}


@dataclass
class Result:
    """One claim's verdict with the evidence that earned it.

    ``verdict`` is one of :data:`VERDICTS`: ``confirmed`` (symbolic proof and agreement at
    every random admissible point), ``confirmed_numerically`` (agreement at every point, no
    symbolic proof found), ``confirmed_up_to`` (``up_to`` says which sign, scale or
    convention the target declares), ``discrepancy`` (``counterexample`` holds both values, the
    model's parameters under ``"point"``, the claim's own symbols under ``"symbols"`` and the
    standing assumptions under ``"assumptions"``; ``repairs`` the edits that fix it, out of
    ``repairs_tried`` candidates; ``cause`` one of :data:`eqaudit.claim.CAUSES`; ``finding``
    the root cause's id), ``unverifiable``, or ``error`` (the claim could not be read:
    ``summary`` says why).  ``readings`` holds the verdict under each other reading of
    garbled text; ``seed_lines`` the lines of the seed file the printed text comes from.
    """

    id: str
    source: str
    equation: str
    section: str
    verdict: str
    published: str
    printed: str
    derived: str
    summary: str
    repairs: list[str] = field(default_factory=list)
    repairs_tried: int = 0  # candidates the repair search tried (0: no search ran)
    counterexample: dict | None = None
    up_to: str | None = None
    proof: str = ""
    points: int = 0
    digits: int = 0
    hypotheses: list[str] = field(default_factory=list)
    transcription: str = ""
    latex_parser: str = ""
    notes: list[str] = field(default_factory=list)
    cause: str = ""
    finding: str = ""
    inherited_from: str = ""
    seed_lines: list[int] = field(default_factory=list)
    readings: list[dict] = field(default_factory=list)

    def to_json(self) -> dict:
        return asdict(self)
