"""Shading-function probes: each WGSL lighting term on the GPU against float64.

``wgsl/probes/terms.wgsl`` ``#include``s the real ``wgsl/chunks/lighting.wgsl`` (through the
package's preprocessor) and has one compute entry point per term; this module fills a storage
buffer with float32 inputs swept over angles and parameters, runs the entry point, and
compares each output with the float64 twin of the term in
:mod:`a4wgpu.backends.numpy.shading` evaluated on the **same float32 inputs** (widened to
float64).  So the error measured is the float32 evaluation error of the term as lavapipe
compiles it — not the rounding of the inputs, which the fragment shaders suffer as well (that is
what ``a4wgpu.diagnostics.stability`` measures).

Per term: the maximum relative error |gpu − ref| / |ref| and the maximum error in units in the
last place of float32 at the reference (ULPs), each with the inputs where it occurs, over the
*well-conditioned region*, and over everything.  The region leaves out the documented guard
regions (where a guard constant replaces the value on purpose) and the inputs where the term
itself is ill-conditioned in float32 (an exponential's tail: the relative error of exp(−x) is
x·ε for an argument rounded with relative error ε — no implementation can do better).

    from a4wgpu.diagnostics.probes import run_probes, format_table
    print(format_table(run_probes()))
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..backends.numpy import shading as sh

WORKGROUP = 64
ENTRY_POINTS = (
    "specular",
    "fresnel",
    "beckmann",
    "geometry",
    "blinn_phong_one",
    "cook_torrance_one",
    "reflection",
)


@dataclass(frozen=True)
class Term:
    """One probed term: its entry point, its inputs, its float64 twin and its stated bound."""

    name: str  # what the table calls it
    entry: str  # compute entry point in wgsl/probes/terms.wgsl
    inputs: Callable[[int, np.random.Generator], np.ndarray]  # (n, 3, 4) float32
    reference: Callable[[np.ndarray], np.ndarray]  # float64 inputs → (n,) or (n, 3) float64
    labels: tuple[tuple[str, int, int], ...]  # (name, vec4 index, component) for the worst case
    valid: Callable[[np.ndarray, np.ndarray], np.ndarray]  # (inputs, ref) → well-conditioned
    region: str  # the well-conditioned region, in words
    allowed: Callable[[np.ndarray], np.ndarray]  # float64 inputs → allowed relative error
    bound: str  # the stated bound, in words (ε = float32 epsilon, 2⁻²³)
    vector: bool = False  # output is a 3-vector (compare as vectors)


@dataclass
class TermResult:
    """A term's measured errors (max relative, max ULPs) and where the worst one sits."""

    term: Term
    count: int
    valid_count: int
    max_rel: float  # over the well-conditioned region
    max_ulp: float
    max_ratio: float = 0.0  # max over the region of (relative error / allowed): ≤ 1 passes
    worst_rel_at: dict[str, float] = field(default_factory=dict)  # where max_rel occurs
    worst: dict[str, float] = field(default_factory=dict)  # where max_ratio occurs
    worst_gpu: float = 0.0
    worst_ref: float = 0.0
    max_rel_all: float = 0.0  # over every input, guard regions included
    worst_all: dict[str, float] = field(default_factory=dict)
    nonfinite: int = 0  # GPU outputs that were NaN or ±Inf (must be 0)

    @property
    def within_bound(self) -> bool:
        return self.nonfinite == 0 and self.max_ratio <= 1.0


# ------------------------------------------------------------------------------------------
# Inputs


def _pack(n: int, **columns: tuple[int, int, np.ndarray]) -> np.ndarray:
    out = np.zeros((n, 3, 4), np.float32)
    for _name, (vec, comp, values) in columns.items():
        out[:, vec, comp] = values
    return out


def _pack_vectors(*vectors: np.ndarray, w: np.ndarray | None = None) -> np.ndarray:
    n = len(vectors[0])
    out = np.zeros((n, 3, 4), np.float32)
    for k, v in enumerate(vectors):
        out[:, k, :3] = v
    if w is not None:
        out[:, 0, 3] = w
    return out


def _cos_sweep(n: int) -> np.ndarray:
    """Cosines over [−0.2, 1], dense near 1 (narrow highlights) and near 0 (grazing)."""
    k = n // 3
    return np.concatenate(
        [np.linspace(-0.2, 1.0, n - 2 * k), 1.0 - np.logspace(-7, 0, k), np.logspace(-8, 0, k)]
    )


def _specular_inputs(n: int, rng: np.random.Generator) -> np.ndarray:
    exponents = np.array([1, 2, 5, 10, 20, 50, 100, 200, 500, 1000], float)
    c = _cos_sweep(max(n // len(exponents), 8))
    cc, ee = np.meshgrid(c, exponents, indexing="ij")
    return _pack(cc.size, cos=(0, 0, cc.ravel()), s=(0, 1, ee.ravel()))


def _fresnel_inputs(n: int, rng: np.random.Generator) -> np.ndarray:
    v = np.concatenate([np.linspace(-0.5, 1.5, n // 2), _cos_sweep(n - n // 2)])
    return _pack(len(v), vh=(0, 0, v))


def _beckmann_inputs(n: int, rng: np.random.Generator) -> np.ndarray:
    ms = np.array([1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0])
    k = max(n // len(ms), 8)
    theta = np.concatenate([np.linspace(0.0, np.pi / 2, k - k // 2), np.logspace(-6, 0, k // 2)])
    tt, mm = np.meshgrid(theta, ms, indexing="ij")
    return _pack(
        tt.size, nh=(0, 0, np.cos(tt).ravel()), s2=(0, 1, np.sin(tt).ravel() ** 2),
        m=(0, 2, mm.ravel()),
    )  # fmt: skip


def _geometry_inputs(n: int, rng: np.random.Generator) -> np.ndarray:
    a = rng.uniform(0.0, 1.0, (n, 4))
    a[: n // 4, 3] = rng.uniform(0.0, 1e-3, n // 4)  # V·H near its floor
    return _pack(n, nh=(0, 0, a[:, 0]), nv=(0, 1, a[:, 1]), nl=(0, 2, a[:, 2]), vh=(0, 3, a[:, 3]))


def _frame_vectors(n: int, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    """Random unit N, and V, L at swept angles from N (some below the horizon)."""
    N = rng.normal(size=(n, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    helper = np.where(np.abs(N[:, :1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
    T = np.cross(N, helper)
    T /= np.linalg.norm(T, axis=1, keepdims=True)
    B = np.cross(N, T)

    def at(theta, phi):
        k = len(theta)
        return np.cos(theta)[:, None] * N[:k] + np.sin(theta)[:, None] * (
            np.cos(phi)[:, None] * T[:k] + np.sin(phi)[:, None] * B[:k]
        )

    tv = np.arccos(rng.uniform(-0.05, 1.0, n))
    tl = np.arccos(rng.uniform(-0.05, 1.0, n))
    phi_l = rng.uniform(0.0, 2 * np.pi, n)
    V = at(tv, np.zeros(n))
    L = at(tl, phi_l)
    # A tenth of the probes sit at the exact mirror direction (the peak of every lobe).
    k = n // 10
    L[:k] = at(tv[:k], np.full(k, np.pi))
    return N, V, L


def _blinn_inputs(n: int, rng: np.random.Generator) -> np.ndarray:
    N, V, L = _frame_vectors(n, rng)
    s = rng.choice([1.0, 5.0, 10.0, 50.0, 100.0, 500.0], n)
    return _pack_vectors(N, V, L, w=s)


def _cook_inputs(n: int, rng: np.random.Generator) -> np.ndarray:
    N, V, L = _frame_vectors(n, rng)
    m = rng.choice([1e-3, 0.05, 0.1, 0.3, 0.5, 1.0], n)
    return _pack_vectors(N, V, L, w=m)


def _reflection_inputs(n: int, rng: np.random.Generator) -> np.ndarray:
    N = rng.normal(size=(n, 3))
    V = rng.normal(size=(n, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    return _pack_vectors(N, V)


# ------------------------------------------------------------------------------------------
# float64 references (on the float32 inputs) and well-conditioned regions

_ONE_LIGHT = (np.zeros((1, 3)), np.ones((1, 3)))


def _blinn_ref(x: np.ndarray) -> np.ndarray:
    N, V, L = x[:, 0, :3], x[:, 1, :3], x[:, 2, :3]
    kd, ks = np.zeros_like(N), np.ones_like(N)
    out = np.empty(len(x))
    for s in np.unique(x[:, 0, 3]):  # blinn_phong takes one shininess
        sel = x[:, 0, 3] == s
        out[sel] = sh.blinn_phong(
            N[sel], V[sel], -L[sel], kd[sel], ks[sel], s, _ONE_LIGHT, np.zeros(3)
        )[:, 0]
    return out


def _cook_ref(x: np.ndarray) -> np.ndarray:
    N, V, L = x[:, 0, :3], x[:, 1, :3], x[:, 2, :3]
    kd, ks = np.zeros_like(N), np.ones_like(N)
    out = np.empty(len(x))
    for m in np.unique(x[:, 0, 3]):
        sel = x[:, 0, 3] == m
        out[sel] = sh.cook_torrance(
            N[sel], V[sel], -L[sel], kd[sel], ks[sel], m, _ONE_LIGHT, np.zeros(3)
        )[:, 0]
    return out


def _beckmann_exponent(n_dot_h, sin2_h, m):
    c = np.clip(n_dot_h, sh.MIN_N_DOT_H, 1.0)
    return sin2_h / (c * c) / np.maximum(m, sh.MIN_ROUGHNESS) ** 2


def _cook_valid(x: np.ndarray, ref: np.ndarray) -> np.ndarray:
    N, V, L = x[:, 0, :3], x[:, 1, :3], x[:, 2, :3]
    return (sh.dot(N, V) >= 1e-2) & (sh.dot(N, L) >= 1e-2) & (_cook_exponent(x)[0] <= 20.0)


def _blinn_valid(x: np.ndarray, ref: np.ndarray) -> np.ndarray:
    N, V, L = x[:, 0, :3], x[:, 1, :3], x[:, 2, :3]
    c = sh.dot(N, sh.safe_normalize(L + V))
    s = x[:, 0, 3]
    return (c > 0.0) & (s * np.abs(np.log(np.clip(c, 1e-300, 1.0))) <= 20.0)


EPS = float(np.finfo(np.float32).eps)  # 2⁻²³ ≈ 1.19e-7


def _cook_exponent(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(tan²θh/m², m) of a Cook-Torrance probe, as the shader forms them."""
    N, V, L, m = x[:, 0, :3], x[:, 1, :3], x[:, 2, :3], np.maximum(x[:, 0, 3], sh.MIN_ROUGHNESS)
    H = sh.safe_normalize(L + V)
    NxH = np.cross(N, H)
    return _beckmann_exponent(sh.dot(N, H), sh.dot(NxH, NxH), m), m


def _cook_allowed(x: np.ndarray) -> np.ndarray:
    # D = exp(−t)/…: t's relative rounding ε costs t·ε; H's direction, rounded by ~ε radians,
    # moves t by 2√t/m·ε (narrow lobes are sensitive to the direction).
    # The dot products carry an absolute error of ~ε: 1/(N·V) (and G's N·L) amplify it.
    t, m = _cook_exponent(x)
    N, V, L = x[:, 0, :3], x[:, 1, :3], x[:, 2, :3]
    cos_terms = 1.0 / sh.dot(N, V) + 1.0 / sh.dot(N, L)
    return 16 * EPS * (1.0 + t + 2.0 * np.sqrt(t) / m + cos_terms)


def _blinn_allowed(x: np.ndarray) -> np.ndarray:
    # pow's own 4ε(1+s), and N·H's absolute rounding ~2ε costs s·2ε/(N·H) relative.
    N, V, L, s = x[:, 0, :3], x[:, 1, :3], x[:, 2, :3], x[:, 0, 3]
    c = np.clip(sh.dot(N, sh.safe_normalize(L + V)), 1e-30, 1.0)
    return 8 * EPS * (1.0 + s + s / c)


TERMS = (
    Term(
        "Blinn-Phong specular max(c,0)^s", "specular", _specular_inputs,
        lambda x: sh.specular_power(x[:, 0, 0], x[:, 0, 1]),
        (("cos", 0, 0), ("s", 0, 1)),
        lambda x, r: (x[:, 0, 0] > 0) & (x[:, 0, 1] * np.abs(np.log(np.clip(x[:, 0, 0], 1e-300, 1)))
                                         <= 20.0),
        "c > 0, s·|ln c| ≤ 20 (result ≥ 2e-9)",
        lambda x: 4 * EPS * (1.0 + x[:, 0, 1]), "4ε(1+s): pow = exp2(s·log2 c)",
    ),
    Term(
        "Fresnel (Schlick)", "fresnel", _fresnel_inputs,
        lambda x: sh.fresnel_schlick(x[:, 0, 0]), (("v_dot_h", 0, 0),),
        lambda x, r: np.ones(len(x), bool), "everywhere",
        lambda x: np.full(len(x), 8 * EPS), "8ε",
    ),
    Term(
        "Beckmann D", "beckmann", _beckmann_inputs,
        lambda x: sh.beckmann_d(x[:, 0, 0], x[:, 0, 1], x[:, 0, 2]),
        (("n_dot_h", 0, 0), ("sin2_h", 0, 1), ("m", 0, 2)),
        lambda x, r: (x[:, 0, 0] >= sh.MIN_N_DOT_H)
        & (_beckmann_exponent(x[:, 0, 0], x[:, 0, 1], x[:, 0, 2]) <= 20.0),
        "N·H ≥ MIN_N_DOT_H, t = tan²θh/m² ≤ 20",
        lambda x: 8 * EPS * (1.0 + _beckmann_exponent(x[:, 0, 0], x[:, 0, 1], x[:, 0, 2])),
        "8ε(1+t): exp(−t) carries t's rounding",
    ),
    Term(
        "Geometric attenuation G", "geometry", _geometry_inputs,
        lambda x: sh.geometric_attenuation(x[:, 0, 0], x[:, 0, 1], x[:, 0, 2], x[:, 0, 3]),
        (("n_dot_h", 0, 0), ("n_dot_v", 0, 1), ("n_dot_l", 0, 2), ("v_dot_h", 0, 3)),
        lambda x, r: x[:, 0, 3] >= sh.MIN_V_DOT_H, "V·H ≥ MIN_V_DOT_H",
        lambda x: np.full(len(x), 4 * EPS), "4ε",
    ),
    Term(
        "Blinn-Phong, one light (with H)", "blinn_phong_one", _blinn_inputs, _blinn_ref,
        (("N.x", 0, 0), ("N.y", 0, 1), ("N.z", 0, 2), ("s", 0, 3)),
        _blinn_valid, "N·H > 0, s·|ln N·H| ≤ 20",
        _blinn_allowed, "8ε(1 + s + s/(N·H))",
    ),
    Term(
        "Cook-Torrance BRDF·cos, one light", "cook_torrance_one", _cook_inputs, _cook_ref,
        (("N.x", 0, 0), ("N.y", 0, 1), ("N.z", 0, 2), ("m", 0, 3)),
        _cook_valid, "N·V ≥ 0.01, N·L ≥ 0.01, t = tan²θh/m² ≤ 20",
        _cook_allowed, "16ε(1 + t + 2√t/m + 1/N·V + 1/N·L): D's exponent, H's direction, "
        "the cosines' rounding",
    ),
    Term(
        "Reflection direction R", "reflection", _reflection_inputs,
        lambda x: sh.reflection_dir(x[:, 0, :3], x[:, 1, :3]),
        (("N.x", 0, 0), ("N.y", 0, 1), ("N.z", 0, 2), ("V.x", 1, 0), ("V.y", 1, 1)),
        lambda x, r: np.ones(len(x), bool), "everywhere (|R| = 1)",
        lambda x: np.full(len(x), 4 * EPS), "4ε (vector norm)", vector=True,
    ),
)  # fmt: skip


# ------------------------------------------------------------------------------------------
# GPU


def kernel_source() -> str:
    """The probe module: ``wgsl/probes/terms.wgsl`` with the real chunks pasted in."""
    from ..shaders.preprocess import preprocess
    from ..shaders.sources import source_dir

    wgsl = source_dir("wgsl")
    return preprocess(wgsl / "probes" / "terms.wgsl", wgsl / "chunks", frozenset())


def _probe_frame() -> bytes:
    """Frame uniforms for the one-light probes: a unit light at the origin, no ambient."""
    from ..shaders import interface

    values = interface.FrameValues(
        view=np.eye(4), proj=np.eye(4), view_projection=np.eye(4),
        camera_position=np.zeros(3), exposure=1.0, ambient=np.zeros(3),
        light_positions=np.zeros((1, 3)), light_intensities=np.ones((1, 3)),
        background=np.zeros(3),
    )  # fmt: skip
    return interface.pack_frame(values)


class ProbeRunner:
    """Compiled compute probes on the process's device, one pipeline per entry point.

    A probe module (``wgsl/probes/terms.wgsl`` by default, or the stability probes'
    ``wgsl/stability/``) reads three vec4 per probe from ``probe_in`` (binding 8) and writes one
    vec4 to ``probe_out`` (binding 9); binding 0 is the Frame uniform its lighting terms read.
    """

    def __init__(
        self,
        device: Any | None = None,
        *,
        code: str | None = None,
        entry_points: Sequence[str] = ENTRY_POINTS,
        label: str = "probes",
    ):
        import wgpu

        from ..backends.device import get_device
        from ..errors import ShaderError

        self.wgpu = wgpu
        self.device = device or get_device()
        try:
            module = self.device.create_shader_module(label=label, code=code or kernel_source())
        except Exception as exc:
            raise ShaderError(f"the {label} shader does not compile:\n{exc}") from None
        stage = wgpu.ShaderStage.COMPUTE
        self.layout = self.device.create_bind_group_layout(
            entries=[
                {"binding": 0, "visibility": stage, "buffer": {"type": "uniform"}},
                {"binding": 8, "visibility": stage, "buffer": {"type": "read-only-storage"}},
                {"binding": 9, "visibility": stage, "buffer": {"type": "storage"}},
            ]
        )
        pipeline_layout = self.device.create_pipeline_layout(bind_group_layouts=[self.layout])
        self.pipelines = {
            name: self.device.create_compute_pipeline(
                layout=pipeline_layout, compute={"module": module, "entry_point": name}
            )
            for name in entry_points
        }
        usage = wgpu.BufferUsage
        self.frame = self.device.create_buffer_with_data(data=_probe_frame(), usage=usage.UNIFORM)

    def run(self, entry: str, inputs: np.ndarray, frame: bytes | None = None) -> np.ndarray:
        """Run ``entry`` on (n, 3, 4) float32 inputs; returns (n, 4) float32.

        ``frame`` replaces the default Frame uniform (one light of intensity 1 at the origin).
        """
        usage = self.wgpu.BufferUsage
        n = len(inputs)
        limit = 65535 * WORKGROUP
        if n > limit:
            return np.concatenate(
                [self.run(entry, inputs[i : i + limit], frame) for i in range(0, n, limit)]
            )
        src = self.device.create_buffer_with_data(
            data=np.ascontiguousarray(inputs, np.float32), usage=usage.STORAGE
        )
        dst = self.device.create_buffer(size=n * 16, usage=usage.STORAGE | usage.COPY_SRC)
        uniform = self.frame
        if frame is not None:
            uniform = self.device.create_buffer_with_data(data=frame, usage=usage.UNIFORM)
        group = self.device.create_bind_group(
            layout=self.layout,
            entries=[
                {"binding": 0, "resource": {"buffer": uniform}},
                {"binding": 8, "resource": {"buffer": src}},
                {"binding": 9, "resource": {"buffer": dst}},
            ],
        )
        encoder = self.device.create_command_encoder()
        cpass = encoder.begin_compute_pass()
        cpass.set_pipeline(self.pipelines[entry])
        cpass.set_bind_group(0, group)
        cpass.dispatch_workgroups((n + WORKGROUP - 1) // WORKGROUP)
        cpass.end()
        self.device.queue.submit([encoder.finish()])
        data = self.device.queue.read_buffer(dst)
        return np.frombuffer(data, np.float32).reshape(n, 4).copy()


# ------------------------------------------------------------------------------------------
# Errors


def ulp32(x: np.ndarray) -> np.ndarray:
    """The spacing of float32 numbers at |x| (float64), at least the smallest normal's."""
    a = np.abs(x).astype(np.float32)
    return np.spacing(np.maximum(a, np.finfo(np.float32).tiny)).astype(np.float64)


def _errors(gpu: np.ndarray, ref: np.ndarray, vector: bool) -> tuple[np.ndarray, np.ndarray]:
    """Relative error and error in float32 ULPs of the reference, per probe."""
    if vector:
        diff = np.linalg.norm(gpu - ref, axis=1)
        mag = np.linalg.norm(ref, axis=1)
        ulps = np.abs(gpu - ref).max(axis=1) / ulp32(np.abs(ref).max(axis=1))
    else:
        diff = np.abs(gpu - ref)
        mag = np.abs(ref)
        ulps = diff / ulp32(ref)
    rel = np.where(mag > 0, diff / np.where(mag > 0, mag, 1.0), np.where(diff > 0, np.inf, 0.0))
    return rel, ulps


def evaluate(term: Term, gpu_out: np.ndarray, inputs: np.ndarray) -> TermResult:
    """Compare a term's GPU outputs with its float64 reference on the same inputs."""
    x = inputs.astype(np.float64)
    ref = term.reference(x)
    gpu = gpu_out[:, :3].astype(np.float64) if term.vector else gpu_out[:, 0].astype(np.float64)
    nonfinite = int(np.count_nonzero(~np.isfinite(gpu)))
    rel, ulps = _errors(gpu, ref, term.vector)
    valid = term.valid(x, ref)

    def where(i: int) -> dict[str, float]:
        return {name: float(inputs[i, vec, comp]) for name, vec, comp in term.labels}

    result = TermResult(term, len(x), int(valid.sum()), 0.0, 0.0, nonfinite=nonfinite)
    if valid.any():
        idx = np.flatnonzero(valid)
        ratio = rel[idx] / term.allowed(x[idx])
        result.max_ratio = float(ratio.max())
        worst = idx[np.argmax(ratio)]
        result.max_rel = float(rel[idx].max())
        result.worst_rel_at = where(idx[np.argmax(rel[idx])])
        result.max_ulp = float(ulps[idx].max())
        result.worst = where(worst)
        g, r = gpu[worst], ref[worst]
        result.worst_gpu = float(np.linalg.norm(g) if term.vector else g)
        result.worst_ref = float(np.linalg.norm(r) if term.vector else r)
    worst_all = int(np.argmax(rel))
    result.max_rel_all = float(rel[worst_all])
    result.worst_all = where(worst_all)
    return result


def run_probes(
    count: int = 200_000, *, seed: int = 4620, runner: ProbeRunner | None = None
) -> list[TermResult]:
    """Probe every term on about ``count`` inputs each (seeded, so runs repeat exactly)."""
    runner = runner or ProbeRunner()
    results = []
    for term in TERMS:
        inputs = term.inputs(count, np.random.default_rng(seed))
        results.append(evaluate(term, runner.run(term.entry, inputs), inputs))
    return results


def format_table(results: list[TermResult]) -> str:
    """A markdown table: per term, the errors, the bound, and where the worst case sits."""

    def esc(text: str) -> str:  # a "|" inside a cell would end it
        return text.replace("|", "\\|")

    def fmt_where(w: dict[str, float]) -> str:
        return ", ".join(f"{k}={v:.7g}" for k, v in w.items())

    rows = [
        "| term | probes in region | well-conditioned region | max rel. error | at | max ULPs "
        "| bound (rel.) | max error/bound | worst case vs bound (inputs: gpu vs float64) "
        "| max rel. error, all inputs |",
        "|---|---:|---|---:|---|---:|---|---:|---|---|",
    ]
    for r in results:
        ok = "" if r.within_bound else " **over**"
        rows.append(
            f"| {r.term.name} | {r.valid_count}/{r.count} | {esc(r.term.region)} | "
            f"{r.max_rel:.2e} | {fmt_where(r.worst_rel_at)} | {r.max_ulp:.1f} | "
            f"{esc(r.term.bound)} | {r.max_ratio:.2f}{ok} | "
            f"{fmt_where(r.worst)}: {r.worst_gpu:.8g} vs {r.worst_ref:.8g} | "
            f"{r.max_rel_all:.2e} at {fmt_where(r.worst_all)} |"
        )
    bad = sum(r.nonfinite for r in results)
    rows.append("")
    rows.append(f"non-finite GPU outputs: {bad}")
    return "\n".join(rows)


def format_text(results: list[TermResult], width: int = 100) -> str:
    """The table of :func:`format_table` for a terminal: a block per term, lines of at most
    ``width`` characters (the markdown rows run to 400)."""
    import textwrap

    def where(w: dict[str, float]) -> str:
        return ", ".join(f"{k}={v:.7g}" for k, v in w.items())

    def field(label: str, text: str) -> list[str]:
        return textwrap.wrap(text, width, initial_indent=f"  {label:<10}",
                             subsequent_indent=" " * 12, break_on_hyphens=False)  # fmt: skip

    lines = []
    for r in results:
        verdict = "ok" if r.within_bound else "OVER ITS BOUND"
        lines.append(f"{r.term.name}: {verdict}")
        lines += field("error", f"max rel. {r.max_rel:.2e} at {where(r.worst_rel_at)}; "
                       f"{r.max_ulp:.1f} ULPs; {r.max_ratio:.2f} of the bound")  # fmt: skip
        lines += field("bound", r.term.bound)
        lines += field("region", f"{r.term.region} ({r.valid_count}/{r.count} probes)")
        lines += field("worst", f"{where(r.worst)}: gpu {r.worst_gpu:.8g} vs float64 "
                       f"{r.worst_ref:.8g}")  # fmt: skip
        lines += field("anywhere", f"max rel. {r.max_rel_all:.2e} at {where(r.worst_all)}")
        lines.append("")
    lines.append(f"non-finite GPU outputs: {sum(r.nonfinite for r in results)}")
    return "\n".join(lines)
