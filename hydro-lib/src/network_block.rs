//! Blocks that carry no equations but tell the network something: references,
//! fluids, solver settings. They implement hydro-core's `Block` by hand
//! (the DSL describes equations; these blocks have none), through one
//! helper so that each states only its port and its role.

/// Implements `Block` and `Component` for a one-port, equation-free block.
macro_rules! network_block {
    ($ty:ident, $ports:ident, $name:literal, $doc:literal, $domain:ident, $port:ident, $params:expr) => {
        /// Port handles of the block.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug)]
        pub struct $ports {
            /// The block's conserving port.
            pub $port: hydro_core::component::Port<crate::foundation::domains::$domain>,
        }

        impl hydro_core::network::PortList for $ports {
            fn port_list(&self) -> Vec<(&'static str, hydro_core::network::AnyPort)> {
                vec![(stringify!($port), self.$port.into())]
            }
        }

        impl hydro_core::component::Component for $ty {
            type Ports = $ports;
            fn ports(block: hydro_core::component::BlockId) -> $ports {
                $ports {
                    $port: hydro_core::component::Port::new(block, 0),
                }
            }
        }

        impl hydro_core::component::Block for $ty {
            fn info(&self) -> &'static hydro_core::component::ComponentInfo {
                static INFO: hydro_core::component::ComponentInfo =
                    hydro_core::component::ComponentInfo {
                        name: $name,
                        doc: $doc,
                        nodes: &[hydro_core::component::NodeInfo {
                            name: stringify!($port),
                            domain: <crate::foundation::domains::$domain as hydro_core::component::domain::DomainType>::DOMAIN,
                            doc: "",
                        }],
                        inputs: &[],
                        outputs: &[],
                        variables: &[],
                        branches: &[],
                        parameters: $params,
                        relations: &[],
                        continuous: &[],
                        discrete: &[],
                        uses_fluid: false,
                        jac_y: &[],
                        jac_yp: &[],
                        equations_text: "",
                        dt: hydro_core::component::TimeDerivatives::NONE,
                    };
                &INFO
            }
            fn prepare(&mut self) -> Result<(), Vec<hydro_core::component::ParamError>> {
                self.validate()
            }
            fn start(&self, _y: &mut [f64]) {}
            fn residual(&self, _e: &hydro_core::component::Eval, _r: &mut [f64]) {}
            fn jacobian(
                &self,
                _e: &hydro_core::component::Eval,
                _jy: &mut [f64],
                _jyp: &mut [f64],
            ) {
            }
            fn zero_crossings(&self, _e: &hydro_core::component::Eval, _g: &mut [f64]) {}
            fn role(&self) -> hydro_core::component::Role {
                self.network_role()
            }
        }
    };
}

pub(crate) use network_block;

/// Declares a reference block of one domain: its single node's across
/// variable is zero and the node has no balance (the reference absorbs flow).
macro_rules! reference_block {
    ($(#[$doc:meta])* $ty:ident, $ports:ident, $name:literal, $info_doc:literal, $domain:ident, $port:ident) => {
        $(#[$doc])*
        #[derive(Clone, Debug, Default)]
        pub struct $ty;

        impl $ty {
            fn validate(&self) -> Result<(), Vec<hydro_core::component::ParamError>> {
                Ok(())
            }
            fn network_role(&self) -> hydro_core::component::Role {
                hydro_core::component::Role::Reference
            }
        }

        $crate::network_block::network_block!($ty, $ports, $name, $info_doc, $domain, $port, &[]);

        impl hydro_core::network::Configure for $ty {
            fn parameter_infos(&self) -> &'static [hydro_core::component::ParamInfo] {
                &[]
            }
            fn set(&mut self, name: &str, _value: &hydro_core::param::Value) -> Result<(), String> {
                Err(hydro_core::network::unknown_parameter(name, &[]))
            }
        }
    };
}

pub(crate) use reference_block;
