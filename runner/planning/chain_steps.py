"""A grasp's chain of requests (4.5) planned a request at a time, so that it can pause.

The task planner pauses the nearest chain once its pre-grasp is planned and may never resume
it (runner.planning.grasp_chain.GraspChain.run, its requests planned by
runner.planning.chain_requests.ChainRequests): every request has its own seeded planner, so
a chain's plans do not depend on what was planned in between.
"""

from __future__ import annotations

from collections.abc import Generator

from runner.planning.task_plan import GraspAttempt, RequestResult

# The steps of a chain: the requests planned so far after each one, then its attempt.
Steps = Generator[list[RequestResult], None, GraspAttempt]


class ChainSteps:
    """A chain's steps advanced on demand; `attempt` once the chain has ended (else None)."""

    def __init__(self, steps: Steps) -> None:
        self.steps = steps
        self.attempt: GraspAttempt | None = None

    def advance(self) -> list[RequestResult] | None:
        """Plan the next request: the requests planned so far, or None when the chain ended."""
        try:
            return next(self.steps)
        except StopIteration as end:
            self.attempt = end.value
            return None

    def until(self, planned: int) -> list[RequestResult] | None:
        """Advance until `planned` requests are planned (those), or None when the chain ended."""
        while self.attempt is None:
            done = self.advance()
            if done is not None and len(done) >= planned:
                return done
        return None

    def finish(self) -> GraspAttempt:
        """Plan the rest of the chain: its attempt."""
        while self.attempt is None:
            self.advance()
        return self.attempt
