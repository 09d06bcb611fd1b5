"""The exchange of one communication point as a schedule of get and set calls, derived from the system.

Both stepping loops (the C one in cosim/native/cosim_loop.c and the Python
reference in master.Loop.run) run the same schedule, so they make the same
calls in the same order. The values of every recorded variable live in one
row, component by component; each component's part starts with its Real
outputs (document order), then its Real inputs and locals (document order).

Couplings:

- gauss-seidel: the components in a topological order of their
  direct-feedthrough dependencies (system.order); each one gets the values of
  the components before it, then its outputs are read. An input whose source
  comes later in that order (a "back" connection, never a direct feedthrough by
  construction of the order) is set after the sweep, so it takes this
  communication point's value before the step.
- jacobi: every output is read first, from the inputs of the previous
  exchange; then every input is set.

A component with inputs still to set and no direct feedthrough from them has
only its outputs read in the sweep and all its values read at the end (so
its locals see this exchange's inputs); any other is read once, fully, where its
outputs are needed: under jacobi a feedthrough component records what it sent.
"""
from __future__ import annotations

from dataclasses import dataclass

from .system import Connection, System


@dataclass(frozen=True)
class Get:
    component: int
    names: tuple[str, ...]
    offset: int                 # where in the row of values they go


@dataclass(frozen=True)
class Set:
    component: int
    names: tuple[str, ...]      # the inputs
    sources: tuple[int, ...]    # where in the row of values each one's value is


@dataclass(frozen=True)
class Layout:
    components: tuple[str, ...]                # stepping order (the system's)
    names: dict[str, tuple[str, ...]]          # component -> recorded variables, outputs first
    offsets: dict[str, int]

    @property
    def width(self) -> int:
        return sum(len(n) for n in self.names.values())

    def columns(self) -> list[str]:
        return ["time"] + [f"{c}.{n}" for c in self.components for n in self.names[c]]

    def outputs(self, system: System, component: str) -> tuple[str, ...]:
        return tuple(system.interface(component).names(("output",)))

    def at(self, qualified: str) -> int:
        component, _, name = qualified.partition(".")
        return self.offsets[component] + self.names[component].index(name)


def layout(system: System) -> Layout:
    names, offsets, offset = {}, {}, 0
    for c in system.components:
        iface = system.interface(c)
        outputs = iface.names(("output",))
        names[c] = tuple(outputs + [n for n in iface.names(("input", "local")) if n not in outputs])
        offsets[c] = offset
        offset += len(names[c])
    return Layout(tuple(system.components), names, offsets)


def _set(system: System, lay: Layout, component: str, connections: list[Connection]) -> Set:
    return Set(lay.components.index(component), tuple(c.parts[3] for c in connections),
               tuple(lay.at(c.start) for c in connections))


def _feeds_through(system: System, component: str, connections: list[Connection]) -> bool:
    iface = system.interface(component)
    inputs = {c.parts[3] for c in connections}
    return any(inputs & set(iface.feedthrough(o)) for o in iface.names(("output",), None))


def exchange(system: System, order: list[str], lay: Layout, jacobi: bool) -> list[Get | Set]:
    """The calls of one exchange (see the module's docstring)."""
    ops: list[Get | Set] = []
    position = {c: i for i, c in enumerate(order)}
    later: dict[str, list[Connection]] = {}
    reread: list[str] = []
    for c in order:
        inputs = system.inputs_of(c)
        forward = [] if jacobi else [x for x in inputs if position[x.parts[0]] < position[c]]
        if forward:
            ops.append(_set(system, lay, c, forward))
        later[c] = [x for x in inputs if x not in forward]
        index = lay.components.index(c)
        if later[c] and not _feeds_through(system, c, later[c]):
            outputs = lay.outputs(system, c)
            if outputs:
                ops.append(Get(index, outputs, lay.offsets[c]))
            reread.append(c)
        else:
            ops.append(Get(index, lay.names[c], lay.offsets[c]))
    ops += [_set(system, lay, c, later[c]) for c in order if later[c]]
    ops += [Get(lay.components.index(c), lay.names[c], lay.offsets[c]) for c in reread]
    return ops


def initial_exchange(system: System, order: list[str], lay: Layout) -> list[Get | Set]:
    """In initialization mode, before the first step: each component gets the outputs of those before it
    in the gauss-seidel order (so that, e.g., the controller takes e2(0) from x(0)); the others keep their
    inputs' start values until the first exchange."""
    ops: list[Get | Set] = []
    position = {c: i for i, c in enumerate(order)}
    for c in order:
        forward = [x for x in system.inputs_of(c) if position[x.parts[0]] < position[c]]
        if forward:
            ops.append(_set(system, lay, c, forward))
        if any(position[x.parts[2]] > position[c] for x in system.connections if x.parts[0] == c):
            ops.append(Get(lay.components.index(c), lay.outputs(system, c), lay.offsets[c]))
    return ops
