"""A mission's MCAP recording, read back with ``mcap``, and its live Foxglove server."""

import asyncio
import json
import socket
import subprocess
import sys
import time

import pytest

from conftest import ROOT, run_cli
from kbsearch.mission import MissionConfig, run_mission
from kbsearch.mission.playback import describe, log_times, messages

S1 = ROOT / "sim" / "scenarios" / "paper" / "s1.yaml"
CHANNELS = {
    "/camera/color",
    "/camera/depth",
    "/camera/calibration",
    "/tf",
    "/map",
    "/map/voxels",
    "/faces",
    "/scenes",
    "/plan",
    "/inspection_points",
    "/events",
    "/result",
}


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A planned mission in s1, recorded, with compute time left out."""
    out = tmp_path_factory.mktemp("recorded")
    result = run_mission(MissionConfig(S1, "planned", 0, out, 900, False, pictures=False))
    assert result.outcome == "found", result.error
    return out, result


def test_the_recording_holds_every_channel_in_order(recorded):
    out, result = recorded
    info = describe(out)
    channels = info["channels"]
    assert set(channels) == CHANNELS
    counts = {topic: c["messages"] for topic, c in channels.items()}
    lines = (out / "events.log").read_text().splitlines()
    assert counts["/events"] == len(lines)
    assert counts["/result"] == 1
    frames = counts["/camera/color"]  # every capture and glance
    assert frames > result.captures
    assert counts["/camera/depth"] == counts["/tf"] == counts["/map"] == frames
    assert counts["/camera/calibration"] == frames
    assert counts["/map/voxels"] == result.captures
    assert counts["/plan"] == counts["/inspection_points"] == len(result.plans)
    # each round keeps its plan's expectation and what it took
    assert result.plans and all(p["realised_s"] >= 0 for p in result.plans)
    assert result.first_target_sight_s is not None
    times = log_times(out)
    assert times == sorted(times), "a timestamp goes back"
    assert info["end_s"] == pytest.approx(result.mission_time_s, abs=1e-6)
    logged = [m.message for topic, _, m in messages(out, ["/events"])]
    assert logged == lines


def test_the_last_scenes_are_the_kbs_final_scenes(recorded):
    out, result = recorded
    *_, (_, _, last) = messages(out, ["/scenes"])
    shapes: dict[str, set[str]] = {}
    for entity in last.entities:
        scene = entity.id.split("/")[0]
        shapes.setdefault(scene, set()).update(
            kv.value for kv in entity.metadata if kv.key == "shape"
        )
    assert len(shapes) == result.scenes_final
    assert all("TargetBox" in held for held in shapes.values())  # located: every scene has it
    ((_, _, payload),) = messages(out, ["/result"])
    assert payload["mission_time_s"] == result.mission_time_s


def test_no_record_leaves_no_recording_and_the_same_mission(recorded, tmp_path):
    out, result = recorded
    plain = run_mission(
        MissionConfig(S1, "planned", 0, tmp_path, 900, False, pictures=False, record=False)
    )
    assert not (tmp_path / "mission.mcap").exists()
    assert plain.mission_time_s == result.mission_time_s
    assert (tmp_path / "events.log").read_text() == (out / "events.log").read_text()


def test_record_info_prints_the_channels_and_refuses_what_is_not_a_recording(recorded, tmp_path):
    out, _ = recorded
    shown = run_cli("record-info", str(out))
    assert shown.returncode == 0, shown.stderr
    assert all(topic in shown.stdout for topic in CHANNELS)
    as_json = json.loads(run_cli("record-info", str(out), "--json").stdout)
    assert as_json["channels"]["/result"]["messages"] == 1
    picture = tmp_path / "end.png"
    assert run_cli("record-info", str(out), "--picture", str(picture)).returncode == 0
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    (tmp_path / "mission.mcap").write_text("not a recording")
    for bad in (tmp_path, tmp_path / "missing"):
        refused = run_cli("record-info", str(bad))
        assert refused.returncode == 2 and len(refused.stderr.strip().splitlines()) == 1


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _live_mission(out, port: int) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "kbsearch", "run", str(S1), "--out", str(out)]
        + ["--no-compute-time", "--no-record", "--no-pictures", "--live", "--port", str(port)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _connect(port: int, deadline: float):
    while True:
        try:
            return socket.create_connection(("127.0.0.1", port), timeout=1)
        except OSError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.1)


async def _tf_messages(port: int, wanted: int) -> int:
    import websockets

    async with websockets.connect(
        f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"]
    ) as client:
        channels: dict[str, int] = {}
        while "/tf" not in channels:
            message = json.loads(await asyncio.wait_for(client.recv(), 10))
            channels |= {c["topic"]: c["id"] for c in message.get("channels", [])}
        subscribe = {"op": "subscribe", "subscriptions": [{"id": 7, "channelId": channels["/tf"]}]}
        await client.send(json.dumps(subscribe))
        received = 0
        while received < wanted:
            message = await asyncio.wait_for(client.recv(), 20)
            if isinstance(message, bytes) and message[0] == 1:  # message data
                assert int.from_bytes(message[1:5], "little") == 7
                received += 1
        return received


def test_a_live_client_receives_the_robots_frames_while_the_mission_runs(tmp_path):
    port = _free_port()
    mission = _live_mission(tmp_path, port)
    try:
        _connect(port, time.monotonic() + 30).close()
        assert asyncio.run(_tf_messages(port, 3)) == 3
        assert mission.poll() is None, "the mission ended before the client was served"
    finally:
        mission.wait(timeout=120)
    assert json.loads((tmp_path / "result.json").read_text())["outcome"] == "found"


async def _stall(port: int, mission: subprocess.Popen) -> None:
    """Subscribe to every channel, then read nothing until the mission ends."""
    import websockets

    async with websockets.connect(
        f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"], max_queue=1
    ) as client:
        channels: list[int] = []
        while not channels:
            message = json.loads(await asyncio.wait_for(client.recv(), 10))
            channels = [c["id"] for c in message.get("channels", [])]
        subscriptions = [{"id": i, "channelId": c} for i, c in enumerate(channels)]
        await client.send(json.dumps({"op": "subscribe", "subscriptions": subscriptions}))
        while mission.poll() is None:
            await asyncio.sleep(0.2)


def test_a_client_that_never_reads_does_not_slow_the_mission(recorded, tmp_path):
    """It subscribes to every channel and then reads nothing: the mission ends, in the
    same mission time as without a client."""
    _, result = recorded
    port = _free_port()
    mission = _live_mission(tmp_path, port)
    _connect(port, time.monotonic() + 30).close()
    asyncio.run(asyncio.wait_for(_stall(port, mission), 120))
    assert mission.wait(timeout=10) == 0, mission.stderr.read()
    live = json.loads((tmp_path / "result.json").read_text())
    assert live["mission_time_s"] == result.mission_time_s


def test_a_recording_that_fails_stops_itself_and_not_the_mission(tmp_path, monkeypatch, caplog):
    from kbsearch.mission.recording import Recording

    def broken(self, stamp, voxels):
        raise OSError("no space left on device")

    monkeypatch.setattr(Recording, "_grid", broken)
    result = run_mission(MissionConfig(S1, "planned", 0, tmp_path, 900, False, pictures=False))
    assert result.outcome == "found", result.error
    assert "recording stopped: OSError: no space left on device" in caplog.text
    assert (tmp_path / "result.json").exists() and (tmp_path / "mission.mcap").exists()
