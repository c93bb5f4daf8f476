//! Segmented Pipeline (SimHydraulics/Pipelines).
//!
//! A chain of N segments, after the errata (figures lost):
//! ```text
//! A ─R₀─ n₀ ─I₀─ N₁ ─I₁─ nn₁ ─R₁─ N₂ ─I₂─ nn₂ ─R₂─ … N_N ─I_N─ nn_N ─R_N─ B
//!                │                 │                    │
//!               C₁                C₂                   C_N
//! ```
//! N + 1 Resistive Tubes (circular, d, length L/(N+1), equivalent length
//! L_eq/(N+1)), N + 1 Fluid Inertias (area π·d²/4, length L/(N+1)) and N
//! Constant Volume Chambers (d, length L/N, the wall model). The manual's
//! "Pipe cross section type" is a copy error: the block is circular only.
//! The manual's rule for N: N > 4L·ω/(π·c) for the highest frequency ω of
//! interest (c the speed of sound).
//!
//! The count of parts is a parameter, so this composite is built in Rust
//! rather than in the DSL's fixed `components` list; parts are named
//! `name.tube0`, `name.inertia0`, `name.chamber1`, …

use hydro_core::component::{ParamDefault, ParamError, ParamInfo, Port, domain::Hydraulic};
use hydro_core::network::{Addable, Circuit};

use crate::foundation::hydraulic::elements::{ConstantVolumeChamber, FluidInertia, ResistiveTube};

/// Segmented Pipeline: friction, inertia and compressibility in N segments.
#[derive(Clone, Debug)]
pub struct SegmentedPipeline {
    /// Pipe internal diameter \[m\].
    pub diameter: f64,
    /// Pipe length \[m\].
    pub length: f64,
    /// Number of segments N.
    pub segments: i64,
    /// Aggregate equivalent length of local resistances \[m\].
    pub length_eq: f64,
    /// Internal surface roughness height \[m\].
    pub roughness: f64,
    /// Laminar flow upper margin.
    pub re_l: f64,
    /// Turbulent flow lower margin.
    pub re_t: f64,
    /// Pipe wall type: "Rigid" or "Compliant".
    pub wall: String,
    /// Static pressure-diameter coefficient \[m/Pa\].
    pub kp: f64,
    /// Viscoelastic process time constant \[s\].
    pub tau: f64,
    /// Specific heat ratio.
    pub n: f64,
}

impl Default for SegmentedPipeline {
    fn default() -> Self {
        SegmentedPipeline {
            diameter: 0.01,
            length: 5.0,
            segments: 1,
            length_eq: 1.0,
            roughness: 1.5e-5,
            re_l: 2000.0,
            re_t: 4000.0,
            wall: "Rigid".into(),
            kp: 2e-10,
            tau: 0.008,
            n: 1.4,
        }
    }
}

/// Port handles of a [`SegmentedPipeline`].
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug)]
pub struct SegmentedPipelinePorts {
    /// Pipe inlet.
    pub A: Port<Hydraulic>,
    /// Pipe outlet.
    pub B: Port<Hydraulic>,
}

impl SegmentedPipeline {
    /// Sets the number of segments.
    pub fn segments(mut self, n: i64) -> Self {
        self.segments = n;
        self
    }

    /// Sets the pipe length \[m\].
    pub fn length(mut self, l: f64) -> Self {
        self.length = l;
        self
    }

    /// Sets the wall type ("Rigid" or "Compliant").
    pub fn wall(mut self, w: &str) -> Self {
        self.wall = w.into();
        self
    }

    fn check(&self) -> Vec<ParamError> {
        let mut e = Vec::new();
        let mut bad = |param: &str, ok: bool, what: &str| {
            if !ok {
                e.push(ParamError {
                    param: param.into(),
                    message: what.into(),
                });
            }
        };
        bad("segments", self.segments >= 1, "must be at least 1");
        bad("diameter", self.diameter > 0.0, "must be positive");
        bad("length", self.length > 0.0, "must be positive");
        bad(
            "wall",
            ["Rigid", "Compliant"].contains(&self.wall.as_str()),
            "options are \"Rigid\", \"Compliant\"",
        );
        e
    }

    /// Ports and parameters of the composite (it has no equations of its own).
    pub fn info() -> &'static hydro_core::component::ComponentInfo {
        static INFO: hydro_core::component::ComponentInfo = hydro_core::component::ComponentInfo {
            name: "SegmentedPipeline",
            doc: "Segmented Pipeline: friction, inertia and compressibility in N segments.",
            nodes: &[
                hydro_core::component::NodeInfo {
                    name: "A",
                    domain: hydro_core::component::Domain::Hydraulic,
                    doc: "Pipe inlet.",
                },
                hydro_core::component::NodeInfo {
                    name: "B",
                    domain: hydro_core::component::Domain::Hydraulic,
                    doc: "Pipe outlet.",
                },
            ],
            inputs: &[],
            outputs: &[],
            variables: &[],
            branches: &[],
            parameters: &[
                ParamInfo {
                    name: "diameter",
                    unit: "m",
                    default: ParamDefault::Scalar(0.01),
                    options: &[],
                    doc: "Pipe internal diameter.",
                },
                ParamInfo {
                    name: "length",
                    unit: "m",
                    default: ParamDefault::Scalar(5.0),
                    options: &[],
                    doc: "Pipe length.",
                },
                ParamInfo {
                    name: "segments",
                    unit: "1",
                    default: ParamDefault::Integer(1),
                    options: &[],
                    doc: "Number of segments.",
                },
                ParamInfo {
                    name: "length_eq",
                    unit: "m",
                    default: ParamDefault::Scalar(1.0),
                    options: &[],
                    doc: "Aggregate equivalent length of local resistances.",
                },
                ParamInfo {
                    name: "roughness",
                    unit: "m",
                    default: ParamDefault::Scalar(1.5e-5),
                    options: &[],
                    doc: "Internal surface roughness height.",
                },
                ParamInfo {
                    name: "re_l",
                    unit: "1",
                    default: ParamDefault::Scalar(2000.0),
                    options: &[],
                    doc: "Laminar flow upper margin.",
                },
                ParamInfo {
                    name: "re_t",
                    unit: "1",
                    default: ParamDefault::Scalar(4000.0),
                    options: &[],
                    doc: "Turbulent flow lower margin.",
                },
                ParamInfo {
                    name: "wall",
                    unit: "1",
                    default: ParamDefault::Option("Rigid"),
                    options: &["Rigid", "Compliant"],
                    doc: "Pipe wall type.",
                },
                ParamInfo {
                    name: "kp",
                    unit: "m/Pa",
                    default: ParamDefault::Scalar(2e-10),
                    options: &[],
                    doc: "Static pressure-diameter coefficient.",
                },
                ParamInfo {
                    name: "tau",
                    unit: "s",
                    default: ParamDefault::Scalar(0.008),
                    options: &[],
                    doc: "Viscoelastic process time constant.",
                },
                ParamInfo {
                    name: "n",
                    unit: "1",
                    default: ParamDefault::Scalar(1.4),
                    options: &[],
                    doc: "Specific heat ratio.",
                },
            ],
            relations: &[],
            discrete: &[],
            uses_fluid: false,
            jac_y: &[],
            jac_yp: &[],
            equations_text: "composite of: tube0..tubeN, inertia0..inertiaN, chamber1..chamberN\n",
            dt: hydro_core::component::TimeDerivatives::NONE,
        };
        &INFO
    }
}

impl Addable for SegmentedPipeline {
    type Ports = SegmentedPipelinePorts;

    fn add_to(self, c: &mut Circuit, name: &str) -> SegmentedPipelinePorts {
        c.defer_errors(name, self.check());
        let n = self.segments.max(1) as usize;
        let parts = (n + 1) as f64;
        let tube = |k: usize, c: &mut Circuit| {
            let t = ResistiveTube::default()
                .diameter(self.diameter)
                .length(self.length / parts)
                .length_eq(self.length_eq / parts)
                .roughness(self.roughness)
                .re_l(self.re_l)
                .re_t(self.re_t);
            c.add(&format!("{name}.tube{k}"), t)
        };
        let inertia = |k: usize, c: &mut Circuit| {
            let i = FluidInertia::default()
                .area(std::f64::consts::PI * self.diameter * self.diameter / 4.0)
                .length(self.length / parts);
            c.add(&format!("{name}.inertia{k}"), i)
        };
        // A ─R₀─ n₀ ─I₀─ N₁ (C₁) ─I₁─ nn₁ ─R₁─ N₂ (C₂) … N_N ─I_N─ nn_N ─R_N─ B
        let first = tube(0, c);
        let mut node = first.B;
        let i0 = inertia(0, c);
        c.connect(node, i0.A);
        node = i0.B;
        for k in 1..=n {
            let chamber = ConstantVolumeChamber::default()
                .spec("By length and diameter")
                .wall(&self.wall)
                .d0(self.diameter)
                .length(self.length / n as f64)
                .kp(self.kp)
                .tau(self.tau)
                .n(self.n);
            let ch = c.add(&format!("{name}.chamber{k}"), chamber);
            c.connect(node, ch.A);
            let ik = inertia(k, c);
            c.connect(node, ik.A);
            let rk = tube(k, c);
            c.connect(ik.B, rk.A);
            node = rk.B;
        }
        c.name_port(&format!("{name}.A"), first.A);
        c.name_port(&format!("{name}.B"), node);
        SegmentedPipelinePorts {
            A: first.A,
            B: node,
        }
    }
}
