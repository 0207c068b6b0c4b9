"""Pictures of a mission for people: top-down maps of a scenario, the belief, the
track and a round's plan, side-by-side RGB-D frames and the mission's GIF.

Map coordinates are world metres.
"""

import io

import numpy as np
from matplotlib.patches import Circle, Polygon
from PIL import Image  # Pillow comes with matplotlib

from kbsearch.files import write_atomically
from kbsearch.geometry import Pose2D, pose_from_2d
from kbsearch.mapping import FREE, OCCUPIED
from kbsearch.plotting import plt, save_figure
from kbsearch.robot import RGBDFrame
from kbsearch.search.actions import Navigate, action_named
from kbsearch.shapes import ShapeLibrary
from kbsearch.world.scenario import Scenario, obstacle_footprint


def draw_scenario(
    ax, scenario: Scenario, library: ShapeLibrary, palette: dict[str, str], labels: bool = True
) -> None:
    """Draw walls, containers, objects (each face in its colour) and the robot's start."""
    w, h = scenario.aoi
    ax.add_patch(
        Polygon(
            [[0, 0], [w, 0], [w, h], [0, h]], closed=True, fill=False, edgecolor="#555", linewidth=4
        )
    )
    for ob in scenario.obstacles:
        ax.add_patch(
            Polygon(
                obstacle_footprint(ob.size, ob.pose),
                closed=True,
                facecolor="#8c8e92",
                edgecolor="#555",
            )
        )
    for index, obj in enumerate(scenario.objects):
        shape = library[obj.shape]
        pose = pose_from_2d(obj.pose)
        for face in sorted(shape.faces, key=lambda f: f.corners()[:, 2].max()):
            corners = pose.apply(face.corners())
            normal = pose.apply(face.normal()[None])[0] - pose.position
            colour = palette[face.colour]
            if abs(normal[2]) > 0.5:  # a top face: fill it
                ax.add_patch(
                    Polygon(
                        corners[:, :2],
                        closed=True,
                        facecolor=colour,
                        edgecolor="#333",
                        linewidth=0.6,
                        alpha=0.9,
                    )
                )
            else:  # a side face: a thick line along its foot, just outside
                foot = corners[corners[:, 2].argsort()[:2], :2] + normal[:2] * 0.03
                ax.plot(foot[:, 0], foot[:, 1], color=colour, linewidth=3.5, solid_capstyle="butt")
        if labels:
            is_target = obj.shape == scenario.target
            ax.annotate(
                f"{index}: {obj.shape}" + (" (target)" if is_target else ""),
                (obj.pose.x, obj.pose.y),
                xytext=(0, 14),
                textcoords="offset points",
                ha="center",
                fontsize=7,
                weight="bold" if is_target else "normal",
                bbox={"boxstyle": "round,pad=0.2", "fc": "white", "alpha": 0.8},
            )
        if obj.shape == scenario.target:
            ax.add_patch(
                Circle(
                    (obj.pose.x, obj.pose.y),
                    0.45,
                    fill=False,
                    edgecolor="red",
                    linewidth=2,
                    linestyle="--",
                )
            )
    draw_robot(ax, scenario.robot_start, label="start" if labels else None)
    ax.set_xlim(-0.3, w + 0.3)
    ax.set_ylim(-0.3, h + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def draw_robot(
    ax, pose: Pose2D, radius: float = 0.18, label: str | None = None, colour: str = "#222"
) -> None:
    ax.add_patch(Circle((pose.x, pose.y), radius, facecolor=colour, alpha=0.8))
    ax.arrow(
        pose.x,
        pose.y,
        0.4 * np.cos(pose.yaw),
        0.4 * np.sin(pose.yaw),
        width=0.03,
        color=colour,
        length_includes_head=True,
    )
    if label:
        ax.annotate(
            label,
            (pose.x, pose.y),
            xytext=(0, -16),
            textcoords="offset points",
            ha="center",
            fontsize=7,
        )


def save_scenario_map(
    path, scenario: Scenario, library: ShapeLibrary, palette: dict[str, str]
) -> None:
    """Write a top-down overview of a scenario to a PNG."""
    fig, ax = plt.subplots(figsize=(9, 7.4), dpi=110)
    draw_scenario(ax, scenario, library, palette)
    ax.set_title(f"{scenario.name}: {len(scenario.objects)} objects, target {scenario.target}")
    fig.tight_layout()
    save_figure(fig, path)


def save_rgbd(path, frame: RGBDFrame, title: str = "") -> None:
    """Write a frame's RGB and depth side by side to a PNG (invalid depth in grey)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.9), dpi=110)
    left.imshow(frame.rgb)
    left.set_title("RGB")
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("#999")
    shown = right.imshow(np.ma.masked_invalid(frame.depth), cmap=cmap)
    right.set_title("depth (m), grey = invalid")
    fig.colorbar(shown, ax=right, fraction=0.046)
    for ax in (left, right):
        ax.set_xticks([])
        ax.set_yticks([])
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    save_figure(fig, path)


def draw_voxel_map(
    ax, voxels, track=(), views=(), fov_deg: float = 57.0, view_range: float = 4.5
) -> None:
    """Draw the 2D map (occupied dark, seen free light, unknown grey), the track and views."""
    states = voxels.states()
    layer = states[:, :, 1:5]
    image = np.full(layer.shape[:2], 0.72)
    image[(layer == FREE).any(axis=2)] = 0.97
    image[(layer == OCCUPIED).any(axis=2)] = 0.15
    extent = [0, voxels.shape[0] * voxels.resolution, 0, voxels.shape[1] * voxels.resolution]
    ax.imshow(
        image.T, origin="lower", extent=extent, cmap="gray", vmin=0, vmax=1, interpolation="nearest"
    )
    if len(track):
        xy = np.array([[p.x, p.y] for p in track])
        ax.plot(xy[:, 0], xy[:, 1], color="#1f77b4", linewidth=1.5)
    half = np.radians(fov_deg) / 2
    for p in views:
        wedge = [[p.x, p.y]] + [
            [p.x + view_range * np.cos(p.yaw + a), p.y + view_range * np.sin(p.yaw + a)]
            for a in np.linspace(-half, half, 8)
        ]
        ax.add_patch(
            Polygon(
                wedge,
                closed=True,
                facecolor="#ffbf00",
                alpha=0.12,
                edgecolor="#d4a000",
                linewidth=0.5,
            )
        )
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def draw_belief(ax, scenes, library: ShapeLibrary) -> None:
    """Outline every object of every scene (dashed), so the ambiguity shows."""
    for scene in scenes:
        for name, pose in scene:
            corners = pose_from_2d(pose).apply(np.c_[library[name].footprint(), np.zeros(4)])[:, :2]
            ax.add_patch(
                Polygon(
                    corners,
                    closed=True,
                    fill=False,
                    edgecolor="#7b2cbf",
                    linestyle="--",
                    linewidth=1.0,
                )
            )


def save_mission_map(
    path, scenario: Scenario, library: ShapeLibrary, palette, voxels, record, scenes
) -> None:
    """The final map: voxels, the true world, the scenes' objects, the track and the views."""
    fig, ax = plt.subplots(figsize=(9, 7.4), dpi=110)
    draw_voxel_map(ax, voxels, record.track, record.views)
    draw_scenario(ax, scenario, library, palette, labels=True)
    draw_belief(ax, scenes, library)
    if record.track:
        draw_robot(ax, record.track[-1], colour="#1f77b4")
    ax.set_title(f"{scenario.name}: {len(scenes)} scenes (dashed), track and views")
    fig.tight_layout()
    save_figure(fig, path)


def save_mission_gif(
    path, scenario: Scenario, library: ShapeLibrary, palette, record, max_frames: int = 60
) -> None:
    """An animated top-down view of the mission, with the camera frame inset."""
    frames = []
    n = len(record.views)
    picks = np.unique(np.linspace(0, n - 1, min(n, max_frames)).astype(int)) if n else []
    for k in picks:
        fig, ax = plt.subplots(figsize=(6, 5), dpi=70)
        draw_scenario(ax, scenario, library, palette, labels=False)
        upto = record.views[: k + 1]
        xy = np.array([[p.x, p.y] for p in upto])
        ax.plot(xy[:, 0], xy[:, 1], color="#1f77b4", linewidth=1.2)
        draw_robot(ax, upto[-1], colour="#1f77b4")
        inset = ax.inset_axes([0.62, 0.62, 0.36, 0.36])
        inset.imshow(record.thumbnails[k])
        inset.set_xticks([])
        inset.set_yticks([])
        ax.set_title(f"capture {k + 1} of {n}")
        fig.canvas.draw()
        frames.append(Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[..., :3]))
        plt.close(fig)
    if frames:
        buffer = io.BytesIO()
        frames[0].save(
            buffer, format="GIF", save_all=True, append_images=frames[1:], duration=400, loop=0
        )
        write_atomically(path, lambda tmp: tmp.write_bytes(buffer.getvalue()))


# ---- a search plan over the map ----------------------------------------------------------

BRANCH_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def plan_branches(plan: dict, limit: int = 6) -> list[list[dict]]:
    """The root-to-leaf paths of a plan tree (its JSON), each a list of nodes; at most
    ``limit``."""
    nodes = {n["id"]: n for n in plan["nodes"]}
    out: list[list[dict]] = []

    def walk(node_id, path):
        if len(out) >= limit:
            return
        node = nodes[node_id]
        path = path + [node]
        if node["kind"] in ("goal", "replan") or len(path) > 500:
            out.append(path)
        elif node["kind"] == "act":
            walk(node["next"], path)
        else:
            walk(node["if_true"], path)
            walk(node["if_false"], path)

    walk(plan["root"], [])
    return out


def save_plan_map(path, scenario: Scenario, library: ShapeLibrary, palette, document: dict) -> None:
    """Draw a round's search plan over the top-down map: the waypoints, the edges (grey
    when open in every scene, dashed and labelled with the scenes where not), the face
    tokens, and each branch of the plan in its own colour."""
    problem, plan = document["problem"], document["plan"]
    fig, ax = plt.subplots(figsize=(9, 7.4), dpi=110)
    draw_scenario(ax, scenario, library, palette, labels=False)
    everywhere = list(range(problem["scenes"]))
    edges = {e["name"]: e for e in problem["edges"]}
    waypoints = problem["waypoints"]
    for e in problem["edges"]:
        a = waypoints[e["ends"][0]]
        xy = np.array([a[:2]] + e["path"])
        if e["open_in"] == everywhere:
            ax.plot(xy[:, 0], xy[:, 1], color="#bbbbbb", linewidth=1, zorder=2)
        else:
            ax.plot(xy[:, 0], xy[:, 1], color="#555555", linewidth=1, linestyle="--", zorder=2)
            mid = xy[len(xy) // 2]
            ax.annotate("scenes " + ",".join(map(str, e["open_in"])), mid, fontsize=6)
    for t in problem["tokens"]:
        w = waypoints[t["waypoint"]]
        ax.plot([w[0], t["centre"][0]], [w[1], t["centre"][1]], color="#e377c2", linewidth=0.6)
        ax.plot(*t["centre"][:2], marker="*", color="#e377c2", markersize=9, zorder=5)
    for k, branch in enumerate(plan_branches(plan)):
        colour = BRANCH_COLOURS[k % len(BRANCH_COLOURS)]
        offset = 0.04 * k
        for node in branch:
            action = action_named(node["action"]) if node["kind"] == "act" else None
            if isinstance(action, Navigate):
                e = edges[action.edge]
                ends = e["ends"] if action.start == e["ends"][0] else e["ends"][::-1]
                xy = np.array([waypoints[e["ends"][0]][:2]] + e["path"]) + offset
                if ends != e["ends"]:
                    xy = xy[::-1]
                ax.plot(xy[:, 0], xy[:, 1], color=colour, linewidth=2, alpha=0.8, zorder=3)
        leaf = branch[-1]["kind"]
        ax.plot([], [], color=colour, linewidth=2, label=f"branch {k + 1} ({leaf})")
    for k, w in enumerate(waypoints):
        ax.plot(w[0], w[1], marker="s" if k == 0 else "o", color="black", zorder=6)
        ax.annotate(
            f"w{k}" + (" (robot)" if k == 0 else ""),
            w[:2],
            fontsize=8,
            xytext=(4, 4),
            textcoords="offset points",
        )
    expected = document.get("expected_s")
    fixed = document.get("fixed_order_s")
    travel = f"expected travel {expected:.1f} s" if expected is not None else "no expected travel"
    ax.set_title(f"round {document['round']}: {problem['scenes']} scenes, {travel}")
    ax.set_xlabel(
        f"best fixed order: {fixed:.1f} s"
        if fixed is not None
        else "no fixed order reaches every point"
    )
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    save_figure(fig, path)


def save_recording_picture(path, moment: dict, title: str = "") -> None:
    """The end of a recording as its messages show it (:func:`kbsearch.mission.playback.
    last_moment`): the navigation grid, every scene's objects by their faces' outlines
    on the floor, and the robot."""
    fig, ax = plt.subplots(figsize=(9, 7.4), dpi=110)
    grid, cell = moment["grid"], moment["cell_m"]
    ny, nx = grid.shape[:2]
    ax.imshow(grid, origin="lower", extent=(0, nx * cell, 0, ny * cell), interpolation="nearest")
    scenes = sorted({scene for scene, _, _ in moment["faces"]})
    for _, colour, polygon in moment["faces"]:
        ax.add_patch(
            Polygon(
                polygon,
                closed=True,
                facecolor=colour[:3],
                edgecolor="#222",
                linewidth=0.5,
                alpha=0.25 + 0.5 / max(1, len(scenes)),
            )
        )
    if moment["robot"] is not None:
        draw_robot(ax, Pose2D(*moment["robot"]), colour="#1f77b4")
    ax.set_xlim(0, nx * cell)
    ax.set_ylim(0, ny * cell)
    ax.set_aspect("equal")
    ax.set_title(title or f"the recording's last map and {len(scenes)} scenes")
    fig.tight_layout()
    save_figure(fig, path)
