"""The campaign's progress on stderr: a rich progress bar, one line per finished trial above it."""

from __future__ import annotations

from types import TracebackType

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from runner.campaign.trial import TrialResult


def trial_line(trial: TrialResult) -> str:
    """'trial-3: 3/4 jobs succeeded in 31 s; pb_left_top execution_error: …' for a person."""
    ok = sum(j.success for j in trial.jobs)
    failed = "; ".join(
        f"{j.job} {j.failure or j.status}: {j.message}" for j in trial.jobs if not j.success
    )
    line = f"trial-{trial.trial}: {ok}/{len(trial.jobs)} jobs succeeded in {trial.wall:.0f} s"
    return line + (f"; {failed}" if failed else "")


class ProgressBar:
    """Trials done of `total`, jobs succeeded so far, elapsed time; a context manager."""

    def __init__(self, total: int) -> None:
        self.console = Console(stderr=True, highlight=False)
        self.progress = Progress(
            TextColumn("campaign"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("trials · {task.fields[jobs]}"),
            TimeElapsedColumn(),
            console=self.console,
            transient=True,
        )
        self.task = self.progress.add_task("trials", total=total, jobs="no job yet")
        self.jobs = self.succeeded = 0

    def __enter__(self) -> ProgressBar:
        self.progress.start()
        return self

    def __exit__(
        self, kind: type | None, error: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.progress.stop()

    def __call__(self, trial: TrialResult) -> None:
        """A trial finished."""
        self.jobs += len(trial.jobs)
        self.succeeded += sum(j.success for j in trial.jobs)
        self.progress.console.print(trial_line(trial), markup=False, soft_wrap=True)
        jobs = f"{self.succeeded}/{self.jobs} jobs succeeded"
        self.progress.update(self.task, advance=1, jobs=jobs)
