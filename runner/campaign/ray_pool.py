"""Trials on a Ray cluster (the optional extra `shelfbot[ray]`): one `@ray.remote` task per trial.

`address` is what `ray.init` takes: `HOST:PORT` of a running cluster's head, `auto`, or `local`
for a fresh instance on this machine, stopped when the campaign ends. `local` asks Ray for
127.0.0.1, but Ray 2.x still binds its services on every interface: unlike the default process
pool, a Ray campaign listens on the network (the README says so; the test runs it inside a
private network namespace).
Every node needs this shelfbot installed and the task's files at the same paths (the workers
read the URDF and reference images themselves); each trial's run folder is written on the
node that ran it.
"""

from __future__ import annotations

from collections.abc import Iterator

from runner.campaign.exceptions import RayMissingError
from runner.campaign.trial import TrialResult, run_trial

LOCAL = "local"
LOOPBACK = "127.0.0.1"


def _ray(address: str):
    """The ray module, connected to `address`."""
    require_ray(address)
    import ray

    local = {"include_dashboard": False, "_node_ip_address": LOOPBACK} if address == LOCAL else {}
    ray.init(address=address, log_to_driver=False, **local)
    return ray


def ray_results(address: str, calls: list[tuple]) -> Iterator[TrialResult]:
    """run_trial on each call as a Ray task, yielding results as they finish; disconnects after."""
    ray = _ray(address)
    remote = ray.remote(num_cpus=1)(run_trial)
    pending: list = []
    try:
        pending = [remote.remote(*call) for call in calls]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])
    except BaseException:
        for ref in pending:
            ray.cancel(ref, force=True)
        raise
    finally:
        ray.shutdown()


def require_ray(address: str) -> None:
    """Raise RayMissingError unless the optional extra is installed (checked before any run)."""
    try:
        import ray  # noqa: F401
    except ImportError:
        raise RayMissingError(address) from None
