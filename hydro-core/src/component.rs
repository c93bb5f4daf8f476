//! The contract between the `component!` compiler and the runtime.
//!
//! A block sees its unknowns as *slots*, laid out in this order: one across
//! variable per conserving node (`A.p`, `R.v`, ...), one value per signal
//! input, then its own variables (branch through-variables, outputs and
//! internal variables). The assembler maps slots to the network's unknowns.
//! A block writes one residual per own variable; the Jacobian entries with
//! respect to slots and slot derivatives come as values over the static
//! patterns [`ComponentInfo::jac_y`] and [`ComponentInfo::jac_yp`].
//!
//! Every `if` condition of a block that depends on unknowns or time is a
//! relation `lhs op rhs` with a zero-crossing function g = lhs - rhs. The
//! branch in force is a *mode*: the relation's truth value, held constant
//! between located events and passed to the block in [`Eval::modes`].

use std::marker::PhantomData;

use crate::fluid::FluidProps;

/// The number of base dimensions of a dimension vector (`PARAM_DIMS`).
pub use hydro_units::MAX_DIMS;

/// A physical domain of conserving ports: its across and through
/// variables with their SI units. Domains are declared in the library
/// (`domain!` of hydro-macros), not known to the runtime: two ports are of
/// one domain when their domains have the same name.
#[derive(Clone, Copy, Debug)]
pub struct Domain {
    /// Lowercase name, as `hydro blocks --json` prints it (`hydraulic`).
    pub name: &'static str,
    /// The across variable's name and unit (`p`, `Pa`).
    pub across: (&'static str, &'static str),
    /// The through variable's name and unit (`q`, `m^3/s`).
    pub through: (&'static str, &'static str),
    /// Whether the domain carries a working fluid, whose properties the
    /// circuit hands to the blocks of each loop of its nodes (the
    /// hydraulic domain; Simscape's domain parameters).
    pub fluid: bool,
}

impl Domain {
    /// Names of the across and through variables and their SI units.
    pub fn variables(self) -> (&'static str, &'static str, &'static str, &'static str) {
        (self.across.0, self.across.1, self.through.0, self.through.1)
    }

    /// Lowercase name, as `hydro blocks --json` prints it.
    pub fn name(self) -> &'static str {
        self.name
    }
}

impl PartialEq for Domain {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl Eq for Domain {}

impl std::hash::Hash for Domain {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.name.hash(state);
    }
}

/// The type side of domains: each declared domain is a marker type, which
/// makes port connections type-checked by domain.
pub mod domain {
    use super::Domain;

    /// A domain marker type (what `domain!` declares).
    pub trait DomainType: Copy + 'static {
        /// The domain.
        const DOMAIN: Domain;
    }
}

/// A block of a circuit: its index there, and which circuit it is of (so
/// that a handle from another circuit is refused, not taken for the block
/// of that index here).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BlockId {
    circuit: u64,
    index: usize,
}

impl BlockId {
    /// A handle of no circuit's block (what a composite that could not be
    /// built hands out): every circuit refuses it.
    pub const NOWHERE: BlockId = BlockId {
        circuit: 0,
        index: usize::MAX,
    };

    /// Block `index` of circuit `circuit` (a circuit's own tag).
    pub(crate) fn new(circuit: u64, index: usize) -> Self {
        BlockId { circuit, index }
    }

    /// The block's index in its circuit (order of addition).
    pub fn index(self) -> usize {
        self.index
    }

    /// The tag of the circuit the block is of.
    pub(crate) fn circuit(self) -> u64 {
        self.circuit
    }
}

/// A conserving port of domain `D` of a block in a circuit.
#[derive(Clone, Copy, Debug)]
pub struct Port<D> {
    /// The block.
    pub block: BlockId,
    /// Index of the node among the block's nodes.
    pub index: usize,
    _domain: PhantomData<D>,
}

impl<D> Port<D> {
    /// The port `index` of `block`.
    pub fn new(block: BlockId, index: usize) -> Self {
        Port {
            block,
            index,
            _domain: PhantomData,
        }
    }
}

/// A physical-signal input port.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Input {
    /// The block.
    pub block: BlockId,
    /// Index among the block's inputs.
    pub index: usize,
}

/// A physical-signal output port (a variable of its block).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output {
    /// The block.
    pub block: BlockId,
    /// Index of the variable among the block's variables.
    pub var: usize,
}

/// A conserving node of a block.
#[derive(Clone, Copy, Debug)]
pub struct NodeInfo {
    /// Port name as in the manual (`A`, `B`, `P`, `T`, `R`, `C`, ...).
    pub name: &'static str,
    /// Domain.
    pub domain: Domain,
    /// Doc comment.
    pub doc: &'static str,
}

/// A physical-signal port.
#[derive(Clone, Copy, Debug)]
pub struct SignalInfo {
    /// Port name.
    pub name: &'static str,
    /// Unit expression (SI) of the signal.
    pub unit: &'static str,
    /// For outputs: the variable that carries the signal.
    pub var: usize,
    /// Doc comment.
    pub doc: &'static str,
}

/// Initialisation priority of a variable's start value (as Simscape's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Priority {
    /// A guess only.
    Low,
    /// To be honoured.
    High,
}

/// A variable of a block.
#[derive(Clone, Copy, Debug)]
pub struct VarInfo {
    /// Name.
    pub name: &'static str,
    /// SI unit expression.
    pub unit: &'static str,
    /// Start-value priority.
    pub priority: Priority,
    /// Doc comment.
    pub doc: &'static str,
}

/// A through variable flowing from node `from` to node `to` through the block (None: to reference).
#[derive(Clone, Copy, Debug)]
pub struct BranchInfo {
    /// Index of the variable among the block's variables.
    pub var: usize,
    /// Node the flow leaves (enters the block from).
    pub from: Option<usize>,
    /// Node the flow enters.
    pub to: Option<usize>,
}

/// The default of a parameter, in SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamDefault {
    /// A scalar.
    Scalar(f64),
    /// An integer.
    Integer(i64),
    /// A vector.
    Vector(&'static [f64]),
    /// A matrix, row-major.
    Matrix(&'static [&'static [f64]]),
    /// One of the options.
    Option(&'static str),
}

/// A parameter of a block.
#[derive(Clone, Copy, Debug)]
pub struct ParamInfo {
    /// Rust name of the parameter.
    pub name: &'static str,
    /// SI unit expression ("1" for dimensionless).
    pub unit: &'static str,
    /// Default in SI.
    pub default: ParamDefault,
    /// The default as the block declares it, in the manual's unit
    /// (`1e-4 m^2`, `75 degC`, `"By maximum area and opening"`).
    pub declared: &'static str,
    /// Options of an enumerated parameter.
    pub options: &'static [&'static str],
    /// Doc comment (first line: the manual's name of the parameter).
    pub doc: &'static str,
}

/// Whether parameter `name` of `dims` (a component's `PARAM_DIMS`) has the
/// dimension `dim`; true for a name not listed (the setter's absence is
/// the error then). Evaluated at compile time for composites' part values.
pub const fn param_dim_is(
    dims: &[(&str, [i8; hydro_units::MAX_DIMS])],
    name: &str,
    dim: [i8; hydro_units::MAX_DIMS],
) -> bool {
    let mut k = 0;
    while k < dims.len() {
        let (n, d) = dims[k];
        if n.len() == name.len() && bytes_equal(n.as_bytes(), name.as_bytes()) {
            let mut i = 0;
            while i < d.len() {
                // angle is compatible with dimensionless (as in checks)
                if d[i] != dim[i] && i != hydro_units::ANGLE {
                    return false;
                }
                i += 1;
            }
            return true;
        }
        k += 1;
    }
    true
}

const fn bytes_equal(a: &[u8], b: &[u8]) -> bool {
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Comparison of a zero-crossing relation `g op 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RelOp {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl RelOp {
    /// Whether `g op 0` holds.
    pub fn holds(self, g: f64) -> bool {
        match self {
            RelOp::Lt => g < 0.0,
            RelOp::Le => g <= 0.0,
            RelOp::Gt => g > 0.0,
            RelOp::Ge => g >= 0.0,
        }
    }
}

/// Static description of a component type.
#[derive(Debug)]
pub struct ComponentInfo {
    /// Rust type name.
    pub name: &'static str,
    /// Doc comment of the component.
    pub doc: &'static str,
    /// Conserving nodes.
    pub nodes: &'static [NodeInfo],
    /// Signal inputs.
    pub inputs: &'static [SignalInfo],
    /// Signal outputs.
    pub outputs: &'static [SignalInfo],
    /// Own variables (one residual each).
    pub variables: &'static [VarInfo],
    /// Branches that generate node balances.
    pub branches: &'static [BranchInfo],
    /// Parameters.
    pub parameters: &'static [ParamInfo],
    /// Relations: each has a mode (the branch in force) and a function g
    /// whose sign decides it.
    pub relations: &'static [RelOp],
    /// Per relation: a continuous law's switch (`no_event`): no zero
    /// crossing is located; the solver sets its mode from the sign at each
    /// step's converged end and re-corrects the step when it changed.
    /// Otherwise a zero-crossing event.
    pub continuous: &'static [bool],
    /// Discrete variables (values held between events, changed by event actions).
    pub discrete: &'static [VarInfo],
    /// Whether the block reads the fluid properties of its loop.
    pub uses_fluid: bool,
    /// Non-zeros (equation, slot) of dF/dy.
    pub jac_y: &'static [(u32, u32)],
    /// Non-zeros (equation, slot) of dF/dy'.
    pub jac_yp: &'static [(u32, u32)],
    /// The equations and their non-zero derivatives, printed as mathematics.
    pub equations_text: &'static str,
    /// The time derivatives of the block's algebraic equations (for index reduction).
    pub dt: TimeDerivatives,
}

/// Which equations of a block come with their total time derivative
///
/// dF_i/dt = Σ_j ∂F_i/∂y_j · y'_j + ∂F_i/∂t,
///
/// and the static patterns of that derivative's Jacobian. Only equations in
/// which no slot derivative appears are listed (their time derivative needs
/// first derivatives of the slots only). The network's index reduction
/// differentiates these equations; the velocities y'_j are read from
/// [`Eval::yp`], so the derivative's Jacobian with respect to `yp` is the
/// equation's own dF/dy and its Jacobian with respect to `y` holds the
/// second derivatives.
#[derive(Clone, Copy, Debug)]
pub struct TimeDerivatives {
    /// Block equations that have a time derivative, increasing.
    pub equations: &'static [u32],
    /// Non-zeros (equation, slot) of d(dF/dt)/dy.
    pub jac_y: &'static [(u32, u32)],
    /// Non-zeros (equation, slot) of d(dF/dt)/dy'.
    pub jac_yp: &'static [(u32, u32)],
}

impl TimeDerivatives {
    /// No equation is differentiable (equation-free blocks).
    pub const NONE: TimeDerivatives = TimeDerivatives {
        equations: &[],
        jac_y: &[],
        jac_yp: &[],
    };
}

impl ComponentInfo {
    /// Number of slots: nodes, inputs, variables.
    pub fn slots(&self) -> usize {
        self.nodes.len() + self.inputs.len() + self.variables.len()
    }
}

/// Inputs of one evaluation of a block.
#[derive(Clone, Copy, Debug)]
pub struct Eval<'a> {
    /// Time.
    pub t: f64,
    /// Slot values.
    pub y: &'a [f64],
    /// Slot derivatives.
    pub yp: &'a [f64],
    /// Modes (truth value of each relation).
    pub modes: &'a [bool],
    /// Discrete values (changed only by event actions).
    pub discrete: &'a [f64],
    /// Fluid properties of the block's hydraulic loop.
    pub fluid: &'a FluidProps,
}

/// A parameter value that a block refuses.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter `{param}`: {message}")]
pub struct ParamError {
    /// The parameter.
    pub param: String,
    /// What is wrong.
    pub message: String,
}

/// What a block is to the network besides its equations.
#[derive(Clone, Debug, PartialEq)]
pub enum Role {
    /// A block with equations only.
    Ordinary,
    /// A reference: its single node's across variable is zero.
    Reference,
    /// Supplies the fluid of its hydraulic loop.
    Fluid(FluidProps),
    /// Solver settings of its network.
    SolverConfiguration(crate::network::SolverSettings),
}

/// An object-safe block: what the network needs to assemble and evaluate it.
pub trait Block: Send + Sync {
    /// Static description.
    fn info(&self) -> &'static ComponentInfo;
    /// Validates the parameters and precomputes what they determine (tables).
    fn prepare(&mut self) -> Result<(), Vec<ParamError>>;
    /// Start values of the block's own variables.
    fn start(&self, y: &mut [f64]);
    /// Residuals, one per own variable.
    fn residual(&self, e: &Eval, r: &mut [f64]);
    /// Jacobian values over `info().jac_y` and `info().jac_yp`.
    fn jacobian(&self, e: &Eval, jy: &mut [f64], jyp: &mut [f64]);
    /// Zero-crossing functions, one per relation.
    fn zero_crossings(&self, e: &Eval, g: &mut [f64]);
    /// [`Block::residual`] into `r` and [`Block::zero_crossings`] into `g`
    /// at one evaluation, each to the bit as those give it: what following
    /// a block's continuous switches evaluates at every residual. The
    /// `component!` macro computes the subexpressions the two share once.
    fn residual_crossings(&self, e: &Eval, r: &mut [f64], g: &mut [f64]) {
        self.residual(e, r);
        self.zero_crossings(e, g);
    }
    /// Equations of the form `slot_a − slot_b = 0`, as (equation, slot a,
    /// slot b): the network solves them by alias elimination (the two
    /// unknowns become one) instead of keeping them.
    fn alias_equations(&self) -> &'static [(u32, u32, u32)] {
        &[]
    }
    /// Total time derivatives of the equations in `info().dt.equations`,
    /// written at their equation index in `r` (the others are left as they
    /// are); `e.yp` holds the slots' time derivatives.
    fn time_derivative(&self, _e: &Eval, _r: &mut [f64]) {}
    /// Jacobian values of the time derivatives over `info().dt.jac_y` and `info().dt.jac_yp`.
    fn time_derivative_jacobian(&self, _e: &Eval, _jy: &mut [f64], _jyp: &mut [f64]) {}
    /// Start values of the block's discrete variables.
    fn discrete_start(&self, _d: &mut [f64]) {}
    /// Event actions: relation `k` of `flipped` switched to the given truth
    /// value at the event; `d` holds the discrete values, `e` the state (with
    /// the discrete values before the event).
    fn on_event(&self, _e: &Eval, _flipped: &[(usize, bool)], _d: &mut [f64]) {}
    /// The block's network role.
    fn role(&self) -> Role {
        Role::Ordinary
    }
    /// Times at which the block's equations are discontinuous in time (source edges).
    fn time_events(&self, _t0: f64, _t1: f64) -> Vec<f64> {
        Vec::new()
    }
    /// Parameter values as (name, SI value) pairs, for the catalog and reports.
    fn parameter_values(&self) -> Vec<(&'static str, String)> {
        Vec::new()
    }
}

/// A block type with typed port handles.
pub trait Component: Block + Sized + 'static {
    /// The handles of the block's ports, returned by `Circuit::add`.
    type Ports;
    /// Builds the handles for the block with id `block`.
    fn ports(block: BlockId) -> Self::Ports;
}
