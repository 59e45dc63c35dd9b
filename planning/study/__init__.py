"""The paper's study: maps x methods x runs, a resumable store, statistics, figures and a report.

See the docs page "Reproducing the paper" and :class:`Study`.
"""

from planning.errors import ConfigMismatch, StoreError, StudyError
from planning.study.report import success_table, summary_table, write_report
from planning.study.study import CellResult, Study, StudyResult, load_study

__all__ = [
    "CellResult",
    "ConfigMismatch",
    "StoreError",
    "Study",
    "StudyError",
    "StudyResult",
    "load_study",
    "success_table",
    "summary_table",
    "write_report",
]
