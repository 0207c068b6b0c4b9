"""A mission's recording read back with the ``mcap`` reader: what it holds, and its messages.

Independent of foxglove-sdk, which writes it: the file is read as any MCAP
reader reads it, its Foxglove messages decoded from the protobuf schemas the
file itself carries.
"""

import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from mcap.decoder import DecoderFactory
from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoders

from kbsearch.mission.recording import FILE, ROBOT_FRAME, RecordingError


class JsonDecoders(DecoderFactory):
    """JSON messages (the result) as Python values."""

    def decoder_for(self, message_encoding, schema):
        return json.loads if message_encoding == "json" else None


def recording_file(path: Path) -> Path:
    """The recording of a mission folder, or the file itself."""
    path = Path(path)
    file = path / FILE if path.is_dir() else path
    if not file.is_file():
        raise RecordingError(f"{file}: no recording (run the mission without --no-record)")
    return file


def describe(path: Path) -> dict:
    """The channels of a recording (schema, message count), its message count and its time
    span in mission seconds.

    Raises:
        RecordingError: no such file, or not an MCAP file.
    """
    file = recording_file(path)
    try:
        with file.open("rb") as stream:
            summary = make_reader(stream).get_summary()
    except (McapError, ValueError, OSError) as error:
        raise RecordingError(f"{file}: not a readable MCAP file ({error})") from None
    if summary is None or summary.statistics is None:
        raise RecordingError(f"{file}: no summary (the mission did not close it)")
    stats = summary.statistics
    channels = {}
    for channel_id, channel in sorted(summary.channels.items(), key=lambda c: c[1].topic):
        schema = summary.schemas.get(channel.schema_id)
        channels[channel.topic] = {
            "schema": schema.name if schema is not None else channel.message_encoding,
            "messages": stats.channel_message_counts.get(channel_id, 0),
        }
    return {
        "file": str(file),
        "messages": stats.message_count,
        "start_s": stats.message_start_time / 1e9,
        "end_s": stats.message_end_time / 1e9,
        "channels": channels,
    }


def messages(path: Path, topics: list[str] | None = None) -> Iterator[tuple[str, float, object]]:
    """Yield (topic, mission time in s, message) in the order the file holds them; Foxglove
    messages decoded from protobuf, JSON ones (the result) as Python values."""
    file = recording_file(path)
    try:
        with file.open("rb") as stream:
            reader = make_reader(stream, decoder_factories=[ProtobufDecoders(), JsonDecoders()])
            for _, channel, message, decoded in reader.iter_decoded_messages(
                topics=topics, log_time_order=False
            ):
                yield channel.topic, message.log_time / 1e9, decoded
    except McapError as error:
        raise RecordingError(f"{file}: not a readable MCAP file ({error})") from None


def log_times(path: Path) -> list[int]:
    """Every message's log time (ns), in file order, without decoding."""
    file = recording_file(path)
    with file.open("rb") as stream:
        return [m.log_time for _, _, m in make_reader(stream).iter_messages(log_time_order=False)]


def last_moment(path: Path) -> dict:
    """What the recording holds at its end, drawn from its own messages: the navigation
    grid (an (ny, nx, 4) RGBA array and its cell size), the scenes' faces as (scene,
    RGBA colour, (n, 2) floor polygon) and the robot's last floor pose (x, y, yaw)."""
    last = {}
    for topic, _, message in messages(path, ["/map", "/scenes", "/tf"]):
        last[topic] = message
    if "/map" not in last:
        raise RecordingError(f"{recording_file(path)}: no map in the recording")
    grid = last["/map"]
    columns = grid.column_count
    cells = np.frombuffer(grid.data, np.uint8).reshape(-1, columns, 4)
    faces = []
    for entity in last["/scenes"].entities if "/scenes" in last else ():
        scene = entity.id.split("/")[0]
        for triangles in entity.triangles:
            c = triangles.color
            # a face is the quad a-b-c, a-c-d (recording._quad): its corners a, b, c, d
            points = np.array([[p.x, p.y] for p in (triangles.points[i] for i in (0, 1, 2, 5))])
            faces.append((scene, (c.r, c.g, c.b, c.a), points))
    robot = None
    if "/tf" in last:
        base = next(t for t in last["/tf"].transforms if t.child_frame_id == ROBOT_FRAME)
        yaw = 2 * float(np.arctan2(base.rotation.z, base.rotation.w))  # a turn about z alone
        robot = (base.translation.x, base.translation.y, yaw)
    return {"grid": cells, "cell_m": grid.cell_size.x, "faces": faces, "robot": robot}
