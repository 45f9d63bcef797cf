"""What the executor tests (executor_behaviour_test.py, slurm_executor_test.py) run and read:
the tiny 2 m slope of scenarios/tiny-2m.json, shaken briefly or long enough to stop mid-run,
and a job's event log."""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def scenario(shaking_s=0.4):
    """The 2 m tiny slope (a second or two of wall time per simulated second on one thread)."""
    with open(os.path.join(HERE, "scenarios", "tiny-2m.json")) as stream:
        document = json.load(stream)
    document["ground_motion"]["duration_s"] = shaking_s
    return document


def long_scenario(shaking_s):
    """Shaking long enough to be stopped mid-run, with few frames to write."""
    document = scenario(shaking_s)
    document["output"]["frame_interval_s"] = shaking_s / 4
    return document


def log_events(server, job_id, event):
    """The job's log lines (data/logs/JOB.jsonl) of one event."""
    with open(os.path.join(server.data_dir, "logs", job_id + ".jsonl")) as stream:
        return [line for line in map(json.loads, stream) if line["event"] == event]
