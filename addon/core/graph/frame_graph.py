"""The frame graph: what one frame runs, as typed pass nodes with declared reads and writes of
named targets, in execution order. Planning (core/plan.py) builds it from the snapshot and the
settings; the executor (graph/executor.py) runs it. Pure Python: no bpy, no gpu.

A node is a frozen dataclass deriving from PassNode; its class attribute `kind` names the GPU
pass that executes it (a GpuPass subclass with the same `kind`, found by graph/gpu_passes.py).
A target is a texture the graph allocates for the frame (TargetSpec) or one a pass keeps
across frames (`persistent`, e.g. the shadow atlas); a target nobody writes is never made.
"""

from dataclasses import dataclass, field
from typing import ClassVar


class GraphError(ValueError):
    """A frame graph that reads a target before anything writes it, or names one twice."""


@dataclass(frozen=True)
class TargetSpec:
    format: str  # a GPUTexture format: RGBA32F, R32F, DEPTH_COMPONENT32F
    persistent: bool = False  # kept by the pass that writes it between frames, not the pool
    size: tuple | None = None  # (width, height); None: the frame's (post-processing's smaller)

    @property
    def is_depth(self) -> bool:
        return self.format.startswith("DEPTH")


@dataclass(frozen=True, kw_only=True)
class PassNode:
    """One pass of the frame. `sample`: the AA sample the pass belongs to (None: once per
    frame); the executor checks for cancellation when a new sample starts and reports
    progress when one ends."""

    kind: ClassVar[str] = ""
    name: str
    reads: tuple = ()
    writes: tuple = ()
    sample: int | None = None


@dataclass
class FrameGraph:
    width: int
    height: int
    samples: int
    targets: dict = field(default_factory=dict)  # name -> TargetSpec
    nodes: list = field(default_factory=list)  # [PassNode], in execution order
    color_output: str = ""  # the target holding the frame's colour
    depth_output: str | None = None  # the target holding the Z pass, when planned
    data_outputs: tuple = ()  # the targets holding the data passes (core/passes.py), if any
    # The targets holding the light groups drawn beside the colour (FramePlan.light_groups).
    group_outputs: tuple = ()
    vector_output: str | None = None  # the target holding the Vector pass, when planned
    frame: object = None  # the planning data passes read (core/plan.py FramePlan)

    def declare(self, name: str, spec: TargetSpec):
        old = self.targets.get(name)
        if old is not None and old != spec:
            raise GraphError(f"target {name!r} declared as {old} and {spec}")
        self.targets[name] = spec

    def add(self, node: PassNode):
        self.nodes.append(node)

    def validate(self):
        """Unique names; every target read or written is declared; every read of a per-frame
        target comes after a write of it (persistent targets may be read as kept)."""
        seen, written = set(), set()
        for node in self.nodes:
            if node.name in seen:
                raise GraphError(f"two passes are named {node.name!r}")
            seen.add(node.name)
            for target in (*node.reads, *node.writes):
                if target not in self.targets:
                    raise GraphError(f"{node.name} uses the undeclared target {target!r}")
            for target in node.reads:
                if target not in written and not self.targets[target].persistent:
                    raise GraphError(f"{node.name} reads {target!r} before any pass writes it")
            written.update(node.writes)
        for output in (
            self.color_output,
            self.depth_output,
            self.vector_output,
            *self.data_outputs,
            *self.group_outputs,
        ):
            if output is not None and output not in written:
                raise GraphError(f"no pass writes the output {output!r}")
        unused = set(self.targets) - written - {t for n in self.nodes for t in n.reads}
        if unused:
            raise GraphError(f"targets nobody uses: {sorted(unused)}")

    def describe(self) -> str:
        """One line for the stats: size, samples, passes by kind, draws."""
        counts = {}
        for node in self.nodes:
            kind = node.name.split("[")[0]
            counts[kind] = counts.get(kind, 0) + 1
        frame = self.frame
        return (
            f"{self.width}x{self.height} {self.samples} AA | "
            + " + ".join(f"{kind}×{n}" for kind, n in counts.items())
            + f" | {len(frame.draws)} draws, {frame.triangle_count} tris, "
            f"{frame.culled_count} culled"
        )

    def diagram(self) -> str:
        """The graph as Mermaid flowchart text (docs/ARCHITECTURE.md): passes in order, an
        edge from each pass that wrote a target to each pass that reads it, and the outputs."""
        lines = ["flowchart LR"]
        writers, read_since = {}, set()

        def edges(target, reader):
            for source in writers.get(target, []):
                lines.append(f"  n{source} -- {target} --> {reader}")
            read_since.add(target)

        for i, node in enumerate(self.nodes):
            lines.append(f'  n{i}["{node.name}"]')
            for target in node.reads:
                edges(target, f"n{i}")
            for target in node.writes:
                if target in read_since:
                    writers[target], _ = [], read_since.discard(target)
                writers.setdefault(target, []).append(i)
        for label, target in (("Combined", self.color_output), ("Depth", self.depth_output)):
            if target:
                lines.append(f'  {label}(["{label} pass"])')
                edges(target, label)
        return "\n".join(lines)
