"""Ray as the engine of `neuroface generate`: chunks of samples made by worker actors (one face model,
GL context and extractor each) on an embedded local Ray (default) or an existing cluster (`address`).

The driver hands out one chunk at a time per worker and writes every chunk it gets back itself (temp
name + rename, in the data set folder on the driver's machine, so the nodes need no shared disk).  A
worker that dies (killed, its node lost) costs only its chunk in flight: the chunk goes back to the
queue and a new worker takes the dead one's place; a chunk is written once, under its own name, so it
is never duplicated.  What a chunk holds depends only on the seed and the chunk's index (every sample
drawn from rng([seed, index]), every chunk from rest), never on the worker or node that made it."""
import os
from collections import deque

WORKER_RESTARTS = 3       # fresh workers per lost one before generation gives up


class _ChunkWorker:
    """The body of a Ray actor: one FacePipeline, chunks made one at a time (face_controller.dataset)."""

    def __init__(self, width, height):
        from face_controller.dataset import _Worker
        _Worker.init(width, height)
        self.worker = _Worker

    def run_chunk(self, job):
        return self.worker.make_chunk(job)

    def ready(self):
        return os.getpid()


def _init_ray(address, workers):
    """Connect to `address` (HOST:PORT or 'auto') or start an embedded local Ray bound to loopback with
    `workers` CPUs; returns whether a Ray was connected here (and so must be shut down here)."""
    os.environ.setdefault('RAY_USAGE_STATS_ENABLED', '0')   # no usage reports from a generate run
    import logging
    import ray
    from neuroface import quiet
    if ray.is_initialized():
        return False
    # Ray says on every start that it uses a token it found (the cluster set-up of the README relies on
    # one); its warning when authentication is off still shows
    quiet.hide_log_messages('ray._private.authentication.authentication_token_setup',
                            'Token authentication is enabled for this Ray cluster')
    options = {'logging_level': logging.WARNING, 'log_to_driver': False, 'configure_logging': True}
    if address:
        try:
            ray.init(address=address, **options)
        except (ConnectionError, RuntimeError) as error:
            raise RuntimeError(f'--address {address}: no Ray cluster reached ({error})') from None
    else:
        # An embedded Ray needs no other interface than loopback: nothing it opens is reachable from outside.
        with quiet.native_start_up():   # its core's C++ notes go to fd 2 (neuroface.quiet)
            ray.init(num_cpus=workers, include_dashboard=False, _node_ip_address='127.0.0.1', **options)
    return True


def run_chunks(jobs, make_actor_args, write_chunk, workers=None, address=None, on_chunk=None):
    """Make every chunk of `jobs` on Ray workers and `write_chunk(job, rows)` each one as it comes back;
    `on_chunk(job, rows)` is called after each write (progress).  `workers`: how many worker actors (default:
    every CPU of the embedded Ray, or of the cluster).  Returns (workers used, workers lost)."""
    import ray
    started = _init_ray(address, workers or os.cpu_count())
    try:
        if workers is None:
            workers = max(1, int(ray.cluster_resources().get('CPU', 1)))
        workers = max(1, min(workers, len(jobs)))
        actor_class = ray.remote(num_cpus=1, max_restarts=0)(_ChunkWorker)
        spawned = [0]

        def spawn():
            spawned[0] += 1
            return actor_class.remote(*make_actor_args)

        idle = [spawn() for _ in range(workers)]
        queue, pending = deque(jobs), {}
        while queue or pending:
            while queue and idle:
                actor, job = idle.pop(), queue.popleft()
                pending[actor.run_chunk.remote(job)] = (actor, job)
            done, _ = ray.wait(list(pending), num_returns=1)
            actor, job = pending.pop(done[0])
            try:
                rows = ray.get(done[0])
            except ray.exceptions.RayActorError as error:  # the worker's process or node is gone
                if spawned[0] >= workers * (1 + WORKER_RESTARTS):
                    raise RuntimeError(f'generate: {spawned[0] - workers} workers lost; the last one: {error}') from None
                queue.appendleft(job)                        # its chunk is made again, from rest, by another
                idle.append(spawn())
                continue
            except ray.exceptions.RayTaskError as error:     # our own code failed in the worker: a bug, not a loss
                raise RuntimeError(f'generate: chunk {job[1]} failed in a worker:\n{error}') from None
            write_chunk(job, rows)
            if on_chunk is not None:
                on_chunk(job, rows)
            idle.append(actor)
        return workers, spawned[0] - workers
    finally:
        if started:
            ray.shutdown()
