/// The precision this network was compiled for.
pub type F = f64;
/// Step in seconds.
pub const DT: f64 = 0.001f64;
/// The model's name.
pub const NAME: &str = "semg_regression";
/// Probe CSV columns after `t`, in the order of [`Network::probe_values`].
pub const PROBE_COLUMNS: [&str; 19] = [
    "nmf",
    "ae",
    "softdtw",
    "closure",
    "commands[0]",
    "commands[1]",
    "commands[2]",
    "commands[3]",
    "commands[4]",
    "commands[5]",
    "commands[6]",
    "commands[7]",
    "commands[8]",
    "commands[9]",
    "commands[10]",
    "commands[11]",
    "commands[12]",
    "commands[13]",
    "commands[14]",
];
#[cfg(target_endian = "big")]
compile_error!("the constant pool is little-endian");
static BLOB: snnc_runtime::blob::Aligned<[u8; 227456]> = snnc_runtime::blob::Aligned(
    *include_bytes!("constants.bin"),
);
/// Fused outgoing columns of `synergy.rho` (spike height folded in).
static E0_SYNERGY_RHO_COLS: &[[F; 7]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(0) as *const [[F; 7]; 500])
};
/// Fused outgoing columns of `synergy.closure[power]` (spike height folded in).
static E1_SYNERGY_CLOSURE_POWER_COLS: &[[F; 15]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(28032) as *const [[F; 15]; 400])
};
/// Fused outgoing columns of `synergy.closure[tripod]` (spike height folded in).
static E2_SYNERGY_CLOSURE_TRIPOD_COLS: &[[F; 15]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(76032) as *const [[F; 15]; 400])
};
/// Fused outgoing columns of `synergy.closure[ulnar]` (spike height folded in).
static E3_SYNERGY_CLOSURE_ULNAR_COLS: &[[F; 15]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(124032) as *const [[F; 15]; 400])
};
/// Weights of `emg -> features.filtered` (by pre column).
static C0_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(172032) as *const [[F; 8]; 8])
};
/// Weights of `grasp[0] -> synergy.closure[power]` (by pre column).
static C18_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(172544) as *const [[F; 2]; 1])
};
/// Weights of `grasp[1] -> synergy.closure[tripod]` (by pre column).
static C35_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(172608) as *const [[F; 2]; 1])
};
/// Weights of `grasp[2] -> synergy.closure[ulnar]` (by pre column).
static C52_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(172672) as *const [[F; 2]; 1])
};
const N3_FEATURES_FILTERED_BQ0: [snnc_runtime::filters::Biquad<F>; 1] = [
    snnc_runtime::filters::Biquad {
        b: [0.9948761062644452f64, (-1.8923668075383004f64), 0.9948761062644452f64],
        a: [(-1.8923668075383004f64), 0.9897522125288903f64],
    },
];
const N3_FEATURES_FILTERED_BQ1: [snnc_runtime::filters::Biquad<F>; 1] = [
    snnc_runtime::filters::Biquad {
        b: [0.9149691441130826f64, (-1.8299382882261652f64), 0.9149691441130826f64],
        a: [(-1.822694925196308f64), 0.8371816512560225f64],
    },
];
/// Weights of `features.filtered -> features.e` (by pre column).
static C1_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(172736) as *const [[F; 8]; 8])
};
/// Weights of `features.e -> regression.nmf_drives` (by pre column).
static C2_COLS: &[[F; 2]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(173248) as *const [[F; 2]; 8])
};
/// Weights of `features.e -> regression.ae_latent` (by pre column).
static C4_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(173376) as *const [[F; 8]; 8])
};
/// Weights of `features.e -> regression.hidden[0]` (by pre column).
static C6_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(173888) as *const [[F; 8]; 8])
};
/// Weights of `features.e -> regression.hidden[1]` (by pre column).
static C8_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(174400) as *const [[F; 8]; 8])
};
/// Weights of `features.e -> regression.hidden[2]` (by pre column).
static C10_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(174912) as *const [[F; 8]; 8])
};
/// Weights of `features.e -> regression.hidden[3]` (by pre column).
static C12_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(175424) as *const [[F; 8]; 8])
};
/// Weights of `features.e -> regression.hidden[4]` (by pre column).
static C14_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(175936) as *const [[F; 8]; 8])
};
/// Weights of `regression.nmf_drives -> regression.nmf` (by pre column).
static C3_COLS: &[[F; 2]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(176448) as *const [[F; 2]; 2])
};
/// Weights of `regression.ae_latent -> regression.ae` (by pre column).
static C5_COLS: &[[F; 2]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(176512) as *const [[F; 2]; 2])
};
/// Weights of `regression.hidden[0] -> regression.softdtw` (by pre column).
static C7_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(176576) as *const [[F; 1]; 1])
};
/// Weights of `regression.hidden[1] -> regression.softdtw` (by pre column).
static C9_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(176640) as *const [[F; 1]; 1])
};
/// Weights of `regression.hidden[2] -> regression.softdtw` (by pre column).
static C11_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(176704) as *const [[F; 1]; 1])
};
/// Weights of `regression.hidden[3] -> regression.softdtw` (by pre column).
static C13_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(176768) as *const [[F; 1]; 1])
};
/// Weights of `regression.hidden[4] -> regression.softdtw` (by pre column).
static C15_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(176832) as *const [[F; 1]; 1])
};
/// Weights of `regression.softdtw -> synergy.rho` (by pre column).
static C16_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(176896) as *const [[F; 1]; 1])
};
/// Scaled encoders (gain / radius) of `synergy.rho`.
static E0_SYNERGY_RHO_ENC: &[[F; 1]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(176960) as *const [[F; 1]; 500])
};
/// Bias currents of `synergy.rho`.
static E0_SYNERGY_RHO_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(180992) as *const [F; 500])
};
/// Initial voltages of `synergy.rho`.
static E0_SYNERGY_RHO_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(185024) as *const [F; 500])
};
const E0_SYNERGY_RHO_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.103059815705716e-23f64,
    quiet_s: 3.579823502962388e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2387879097296957f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `synergy.closure[power]`.
static E1_SYNERGY_CLOSURE_POWER_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(189056) as *const [[F; 2]; 400])
};
/// Bias currents of `synergy.closure[power]`.
static E1_SYNERGY_CLOSURE_POWER_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(195456) as *const [F; 400])
};
/// Initial voltages of `synergy.closure[power]`.
static E1_SYNERGY_CLOSURE_POWER_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(198656) as *const [F; 400])
};
const E1_SYNERGY_CLOSURE_POWER_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.5774929403946706e-23f64,
    quiet_s: 4.972033111195035e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.9999923007263641f64,
        level: (-1.2696415335682771f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `synergy.closure[tripod]`.
static E2_SYNERGY_CLOSURE_TRIPOD_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(201856) as *const [[F; 2]; 400])
};
/// Bias currents of `synergy.closure[tripod]`.
static E2_SYNERGY_CLOSURE_TRIPOD_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(208256) as *const [F; 400])
};
/// Initial voltages of `synergy.closure[tripod]`.
static E2_SYNERGY_CLOSURE_TRIPOD_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(211456) as *const [F; 400])
};
const E2_SYNERGY_CLOSURE_TRIPOD_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.8995068078212243e-24f64,
    quiet_s: 5.227742543580134e-22f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.9999892737689196f64,
        level: (-1.290769006582168f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `synergy.closure[ulnar]`.
static E3_SYNERGY_CLOSURE_ULNAR_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(214656) as *const [[F; 2]; 400])
};
/// Bias currents of `synergy.closure[ulnar]`.
static E3_SYNERGY_CLOSURE_ULNAR_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(221056) as *const [F; 400])
};
/// Initial voltages of `synergy.closure[ulnar]`.
static E3_SYNERGY_CLOSURE_ULNAR_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(224256) as *const [F; 400])
};
const E3_SYNERGY_CLOSURE_ULNAR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.521556533044138e-24f64,
    quiet_s: 1.4214435445939448e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.9999856068659932f64,
        level: (-1.2844740254463067f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// The model's inputs: set them, then call [`Network::step`]; they hold until changed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// `emg` (8 channels); ros_topic = "/gforce/emg", ros_field = "data", ros_type = "std_msgs/Float64MultiArray", description = "raw 8-channel sEMG of the gForcePro armband at 1 kHz"
    pub emg: [F; 8],
    /// `grasp` (3 channels); ros_topic = "/semg_regression/grasp", ros_field = "data", ros_type = "std_msgs/Float64MultiArray", description = "one-hot: which grasp's synergy maps the closure to the joints"
    pub grasp: [F; 3],
}
impl Inputs {
    pub const ZERO: Inputs = Inputs {
        emg: [0.0; 8],
        grasp: [0.0; 3],
    };
    /// Table rows of `grasp`, in channel order.
    pub const GRASP_ROWS: [&'static str; 3] = ["power", "tripod", "ulnar"];
    pub const GRASP_POWER: usize = 0;
    pub const GRASP_TRIPOD: usize = 1;
    pub const GRASP_ULNAR: usize = 2;
}
impl Default for Inputs {
    fn default() -> Self {
        Self::ZERO
    }
}
/// The model's outputs after the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// `command` (15 channels); ros_topic = "/ub_hand/joint_trajectory", ros_field = "positions", ros_type = "trajectory_msgs/JointTrajectory"
    pub command: [F; 15],
}
impl Outputs {
    pub const ZERO: Outputs = Outputs { command: [0.0; 15] };
    /// Table rows of `command`, in channel order.
    pub const COMMAND_ROWS: [&'static str; 15] = [
        "thumb_rotation",
        "thumb_mcp",
        "thumb_ip",
        "index_abduction",
        "index_mcp",
        "index_pip",
        "middle_abduction",
        "middle_mcp",
        "middle_pip",
        "ring_abduction",
        "ring_mcp",
        "ring_pip",
        "little_abduction",
        "little_mcp",
        "little_pip",
    ];
    pub const COMMAND_THUMB_ROTATION: usize = 0;
    pub const COMMAND_THUMB_MCP: usize = 1;
    pub const COMMAND_THUMB_IP: usize = 2;
    pub const COMMAND_INDEX_ABDUCTION: usize = 3;
    pub const COMMAND_INDEX_MCP: usize = 4;
    pub const COMMAND_INDEX_PIP: usize = 5;
    pub const COMMAND_MIDDLE_ABDUCTION: usize = 6;
    pub const COMMAND_MIDDLE_MCP: usize = 7;
    pub const COMMAND_MIDDLE_PIP: usize = 8;
    pub const COMMAND_RING_ABDUCTION: usize = 9;
    pub const COMMAND_RING_MCP: usize = 10;
    pub const COMMAND_RING_PIP: usize = 11;
    pub const COMMAND_LITTLE_ABDUCTION: usize = 12;
    pub const COMMAND_LITTLE_MCP: usize = 13;
    pub const COMMAND_LITTLE_PIP: usize = 14;
}
impl Default for Outputs {
    fn default() -> Self {
        Self::ZERO
    }
}
/// Run-time parameters (`param` in the model): change them between steps
/// without recompiling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {}
impl Params {
    pub const DEFAULT: Params = Params {};
}
impl Default for Params {
    fn default() -> Self {
        Self::DEFAULT
    }
}
/// The network's state. Every size is a constant and every table a `static`:
/// `step` allocates nothing and has no panicking path.
pub struct Network {
    pub inputs: Inputs,
    pub outputs: Outputs,
    pub params: Params,
    steps: u64,
    /// `weighted` of emg -> features.filtered (64 bytes)
    c0_emg_features_filtered_w: [F; 8],
    /// `weighted` of features.filtered -> features.e (64 bytes)
    c1_features_filtered_features_e_w: [F; 8],
    /// `weighted` of features.e -> regression.nmf_drives (16 bytes)
    c2_features_e_regression_nmf_drives_w: [F; 2],
    /// `weighted` of regression.nmf_drives -> regression.nmf (16 bytes)
    c3_regression_nmf_drives_regression_nmf_w: [F; 2],
    /// `weighted` of features.e -> regression.ae_latent (64 bytes)
    c4_features_e_regression_ae_latent_w: [F; 8],
    /// `weighted` of regression.ae_latent -> regression.ae (16 bytes)
    c5_regression_ae_latent_regression_ae_w: [F; 2],
    /// `weighted` of features.e -> regression.hidden[0] (64 bytes)
    c6_features_e_regression_hidden_0_w: [F; 8],
    /// `weighted` of regression.hidden[0] -> regression.softdtw (8 bytes)
    c7_regression_hidden_0_regression_softdtw_w: [F; 1],
    /// `weighted` of features.e -> regression.hidden[1] (64 bytes)
    c8_features_e_regression_hidden_1_w: [F; 8],
    /// `weighted` of regression.hidden[1] -> regression.softdtw (8 bytes)
    c9_regression_hidden_1_regression_softdtw_w: [F; 1],
    /// `weighted` of features.e -> regression.hidden[2] (64 bytes)
    c10_features_e_regression_hidden_2_w: [F; 8],
    /// `weighted` of regression.hidden[2] -> regression.softdtw (8 bytes)
    c11_regression_hidden_2_regression_softdtw_w: [F; 1],
    /// `weighted` of features.e -> regression.hidden[3] (64 bytes)
    c12_features_e_regression_hidden_3_w: [F; 8],
    /// `weighted` of regression.hidden[3] -> regression.softdtw (8 bytes)
    c13_regression_hidden_3_regression_softdtw_w: [F; 1],
    /// `weighted` of features.e -> regression.hidden[4] (64 bytes)
    c14_features_e_regression_hidden_4_w: [F; 8],
    /// `weighted` of regression.hidden[4] -> regression.softdtw (8 bytes)
    c15_regression_hidden_4_regression_softdtw_w: [F; 1],
    /// inputs (`weighted`) of lowpass group 0 (104 bytes)
    lp0_u: [F; 13],
    /// states (outputs) of lowpass group 0 (104 bytes)
    lp0_x: [F; 13],
    /// inputs (`weighted`) of lowpass group 1 (360 bytes)
    lp1_u: [F; 45],
    /// states (outputs) of lowpass group 1 (360 bytes)
    lp1_x: [F; 45],
    /// fused weighted sums of synergy.rho (56 bytes)
    e0_synergy_rho_acc: [F; 7],
    /// fused weighted sums of synergy.closure[power] (120 bytes)
    e1_synergy_closure_power_acc: [F; 15],
    /// fused weighted sums of synergy.closure[tripod] (120 bytes)
    e2_synergy_closure_tripod_acc: [F; 15],
    /// fused weighted sums of synergy.closure[ulnar] (120 bytes)
    e3_synergy_closure_ulnar_acc: [F; 15],
    /// input of command (120 bytes)
    n2_command_in: [F; 15],
    /// input of features.filtered (64 bytes)
    n3_features_filtered_in: [F; 8],
    /// output of features.filtered (64 bytes)
    n3_features_filtered_out: [F; 8],
    /// biquad states of features.filtered (filter 0) (128 bytes)
    n3_features_filtered_z0: [[[F; 2]; 1]; 8],
    /// biquad states of features.filtered (filter 1) (128 bytes)
    n3_features_filtered_z1: [[[F; 2]; 1]; 8],
    /// window of features.filtered (filter 2) (12864 bytes)
    n3_features_filtered_w2: [snnc_runtime::filters::Window<F, 200>; 8],
    /// input of features.e (64 bytes)
    n4_features_e_in: [F; 8],
    /// output of features.e (64 bytes)
    n4_features_e_out: [F; 8],
    /// input of regression.nmf_drives (16 bytes)
    n5_regression_nmf_drives_in: [F; 2],
    /// output of regression.nmf_drives (16 bytes)
    n5_regression_nmf_drives_out: [F; 2],
    /// input of regression.nmf (16 bytes)
    n6_regression_nmf_in: [F; 2],
    /// output of regression.nmf (8 bytes)
    n6_regression_nmf_out: [F; 1],
    /// input of regression.ae_latent (64 bytes)
    n7_regression_ae_latent_in: [F; 8],
    /// output of regression.ae_latent (16 bytes)
    n7_regression_ae_latent_out: [F; 2],
    /// input of regression.ae (16 bytes)
    n8_regression_ae_in: [F; 2],
    /// output of regression.ae (8 bytes)
    n8_regression_ae_out: [F; 1],
    /// input of regression.hidden[0] (64 bytes)
    n10_regression_hidden_0_in: [F; 8],
    /// output of regression.hidden[0] (8 bytes)
    n10_regression_hidden_0_out: [F; 1],
    /// input of regression.hidden[1] (64 bytes)
    n11_regression_hidden_1_in: [F; 8],
    /// output of regression.hidden[1] (8 bytes)
    n11_regression_hidden_1_out: [F; 1],
    /// input of regression.hidden[2] (64 bytes)
    n12_regression_hidden_2_in: [F; 8],
    /// output of regression.hidden[2] (8 bytes)
    n12_regression_hidden_2_out: [F; 1],
    /// input of regression.hidden[3] (64 bytes)
    n13_regression_hidden_3_in: [F; 8],
    /// output of regression.hidden[3] (8 bytes)
    n13_regression_hidden_3_out: [F; 1],
    /// input of regression.hidden[4] (64 bytes)
    n14_regression_hidden_4_in: [F; 8],
    /// output of regression.hidden[4] (8 bytes)
    n14_regression_hidden_4_out: [F; 1],
    /// input of regression.softdtw (8 bytes)
    n9_regression_softdtw_in: [F; 1],
    /// output of regression.softdtw (8 bytes)
    n9_regression_softdtw_out: [F; 1],
    /// decoded input of synergy.rho (8 bytes)
    e0_synergy_rho_in: [F; 1],
    /// voltages of synergy.rho (4000 bytes)
    e0_synergy_rho_v: [F; 500],
    /// steps left of the refractory periods of synergy.rho (500 bytes)
    e0_synergy_rho_r: [u8; 500],
    /// factors of the steps that end the refractory periods of synergy.rho (4000 bytes)
    e0_synergy_rho_p: [F; 500],
    /// neurons of synergy.rho that spiked this step (2016 bytes)
    e0_synergy_rho_spk: snnc_runtime::Spikes<500>,
    /// decoded input of synergy.closure[power] (16 bytes)
    e1_synergy_closure_power_in: [F; 2],
    /// voltages of synergy.closure[power] (3200 bytes)
    e1_synergy_closure_power_v: [F; 400],
    /// steps left of the refractory periods of synergy.closure[power] (400 bytes)
    e1_synergy_closure_power_r: [u8; 400],
    /// factors of the steps that end the refractory periods of synergy.closure[power] (3200 bytes)
    e1_synergy_closure_power_p: [F; 400],
    /// neurons of synergy.closure[power] that spiked this step (1616 bytes)
    e1_synergy_closure_power_spk: snnc_runtime::Spikes<400>,
    /// decoded input of synergy.closure[tripod] (16 bytes)
    e2_synergy_closure_tripod_in: [F; 2],
    /// voltages of synergy.closure[tripod] (3200 bytes)
    e2_synergy_closure_tripod_v: [F; 400],
    /// steps left of the refractory periods of synergy.closure[tripod] (400 bytes)
    e2_synergy_closure_tripod_r: [u8; 400],
    /// factors of the steps that end the refractory periods of synergy.closure[tripod] (3200 bytes)
    e2_synergy_closure_tripod_p: [F; 400],
    /// neurons of synergy.closure[tripod] that spiked this step (1616 bytes)
    e2_synergy_closure_tripod_spk: snnc_runtime::Spikes<400>,
    /// decoded input of synergy.closure[ulnar] (16 bytes)
    e3_synergy_closure_ulnar_in: [F; 2],
    /// voltages of synergy.closure[ulnar] (3200 bytes)
    e3_synergy_closure_ulnar_v: [F; 400],
    /// steps left of the refractory periods of synergy.closure[ulnar] (400 bytes)
    e3_synergy_closure_ulnar_r: [u8; 400],
    /// factors of the steps that end the refractory periods of synergy.closure[ulnar] (3200 bytes)
    e3_synergy_closure_ulnar_p: [F; 400],
    /// neurons of synergy.closure[ulnar] that spiked this step (1616 bytes)
    e3_synergy_closure_ulnar_spk: snnc_runtime::Spikes<400>,
    /// value of probe `nmf` this step (8 bytes)
    probe0_nmf: [F; 1],
    /// value of probe `ae` this step (8 bytes)
    probe1_ae: [F; 1],
    /// value of probe `softdtw` this step (8 bytes)
    probe2_softdtw: [F; 1],
    /// value of probe `closure` this step (8 bytes)
    probe3_closure: [F; 1],
    /// value of probe `commands` this step (120 bytes)
    probe4_commands: [F; 15],
}
unsafe impl snnc_runtime::Zeroable for Network {}
impl Default for Network {
    fn default() -> Self {
        Self::new()
    }
}
impl Network {
    /// A network in its initial state. It is large for big models: see [`Network::boxed`].
    pub fn new() -> Network {
        Network {
            inputs: Inputs::ZERO,
            outputs: Outputs::ZERO,
            params: Params::DEFAULT,
            steps: 0,
            c0_emg_features_filtered_w: [0.0; 8],
            c1_features_filtered_features_e_w: [0.0; 8],
            c2_features_e_regression_nmf_drives_w: [0.0; 2],
            c3_regression_nmf_drives_regression_nmf_w: [0.0; 2],
            c4_features_e_regression_ae_latent_w: [0.0; 8],
            c5_regression_ae_latent_regression_ae_w: [0.0; 2],
            c6_features_e_regression_hidden_0_w: [0.0; 8],
            c7_regression_hidden_0_regression_softdtw_w: [0.0; 1],
            c8_features_e_regression_hidden_1_w: [0.0; 8],
            c9_regression_hidden_1_regression_softdtw_w: [0.0; 1],
            c10_features_e_regression_hidden_2_w: [0.0; 8],
            c11_regression_hidden_2_regression_softdtw_w: [0.0; 1],
            c12_features_e_regression_hidden_3_w: [0.0; 8],
            c13_regression_hidden_3_regression_softdtw_w: [0.0; 1],
            c14_features_e_regression_hidden_4_w: [0.0; 8],
            c15_regression_hidden_4_regression_softdtw_w: [0.0; 1],
            lp0_u: [0.0; 13],
            lp0_x: [0.0; 13],
            lp1_u: [0.0; 45],
            lp1_x: [0.0; 45],
            e0_synergy_rho_acc: [0.0; 7],
            e1_synergy_closure_power_acc: [0.0; 15],
            e2_synergy_closure_tripod_acc: [0.0; 15],
            e3_synergy_closure_ulnar_acc: [0.0; 15],
            n2_command_in: [0.0; 15],
            n3_features_filtered_in: [0.0; 8],
            n3_features_filtered_out: [0.0; 8],
            n3_features_filtered_z0: [[[0.0; 2]; 1]; 8],
            n3_features_filtered_z1: [[[0.0; 2]; 1]; 8],
            n3_features_filtered_w2: [snnc_runtime::filters::Window::new(); 8],
            n4_features_e_in: [0.0; 8],
            n4_features_e_out: [0.0; 8],
            n5_regression_nmf_drives_in: [0.0; 2],
            n5_regression_nmf_drives_out: [0.0; 2],
            n6_regression_nmf_in: [0.0; 2],
            n6_regression_nmf_out: [0.0; 1],
            n7_regression_ae_latent_in: [0.0; 8],
            n7_regression_ae_latent_out: [0.0; 2],
            n8_regression_ae_in: [0.0; 2],
            n8_regression_ae_out: [0.0; 1],
            n10_regression_hidden_0_in: [0.0; 8],
            n10_regression_hidden_0_out: [0.0; 1],
            n11_regression_hidden_1_in: [0.0; 8],
            n11_regression_hidden_1_out: [0.0; 1],
            n12_regression_hidden_2_in: [0.0; 8],
            n12_regression_hidden_2_out: [0.0; 1],
            n13_regression_hidden_3_in: [0.0; 8],
            n13_regression_hidden_3_out: [0.0; 1],
            n14_regression_hidden_4_in: [0.0; 8],
            n14_regression_hidden_4_out: [0.0; 1],
            n9_regression_softdtw_in: [0.0; 1],
            n9_regression_softdtw_out: [0.0; 1],
            e0_synergy_rho_in: [0.0; 1],
            e0_synergy_rho_v: *E0_SYNERGY_RHO_V0,
            e0_synergy_rho_r: [0; 500],
            e0_synergy_rho_p: [0.0; 500],
            e0_synergy_rho_spk: snnc_runtime::Spikes::new(),
            e1_synergy_closure_power_in: [0.0; 2],
            e1_synergy_closure_power_v: *E1_SYNERGY_CLOSURE_POWER_V0,
            e1_synergy_closure_power_r: [0; 400],
            e1_synergy_closure_power_p: [0.0; 400],
            e1_synergy_closure_power_spk: snnc_runtime::Spikes::new(),
            e2_synergy_closure_tripod_in: [0.0; 2],
            e2_synergy_closure_tripod_v: *E2_SYNERGY_CLOSURE_TRIPOD_V0,
            e2_synergy_closure_tripod_r: [0; 400],
            e2_synergy_closure_tripod_p: [0.0; 400],
            e2_synergy_closure_tripod_spk: snnc_runtime::Spikes::new(),
            e3_synergy_closure_ulnar_in: [0.0; 2],
            e3_synergy_closure_ulnar_v: *E3_SYNERGY_CLOSURE_ULNAR_V0,
            e3_synergy_closure_ulnar_r: [0; 400],
            e3_synergy_closure_ulnar_p: [0.0; 400],
            e3_synergy_closure_ulnar_spk: snnc_runtime::Spikes::new(),
            probe0_nmf: [0.0; 1],
            probe1_ae: [0.0; 1],
            probe2_softdtw: [0.0; 1],
            probe3_closure: [0.0; 1],
            probe4_commands: [0.0; 15],
        }
    }
    /// A network in its initial state, built on the heap.
    #[cfg(feature = "std")]
    pub fn boxed() -> std::boxed::Box<Network> {
        let mut n = snnc_runtime::zeroed::boxed_zeroed::<Network>();
        n.reset();
        n.params = Params::DEFAULT;
        n
    }
    /// Back to the initial state; inputs and outputs are zeroed, parameters kept.
    pub fn reset(&mut self) {
        self.inputs = Inputs::ZERO;
        self.outputs = Outputs::ZERO;
        self.steps = 0;
        self.c0_emg_features_filtered_w = [0.0; 8];
        self.c1_features_filtered_features_e_w = [0.0; 8];
        self.c2_features_e_regression_nmf_drives_w = [0.0; 2];
        self.c3_regression_nmf_drives_regression_nmf_w = [0.0; 2];
        self.c4_features_e_regression_ae_latent_w = [0.0; 8];
        self.c5_regression_ae_latent_regression_ae_w = [0.0; 2];
        self.c6_features_e_regression_hidden_0_w = [0.0; 8];
        self.c7_regression_hidden_0_regression_softdtw_w = [0.0; 1];
        self.c8_features_e_regression_hidden_1_w = [0.0; 8];
        self.c9_regression_hidden_1_regression_softdtw_w = [0.0; 1];
        self.c10_features_e_regression_hidden_2_w = [0.0; 8];
        self.c11_regression_hidden_2_regression_softdtw_w = [0.0; 1];
        self.c12_features_e_regression_hidden_3_w = [0.0; 8];
        self.c13_regression_hidden_3_regression_softdtw_w = [0.0; 1];
        self.c14_features_e_regression_hidden_4_w = [0.0; 8];
        self.c15_regression_hidden_4_regression_softdtw_w = [0.0; 1];
        self.lp0_u = [0.0; 13];
        self.lp0_x = [0.0; 13];
        self.lp1_u = [0.0; 45];
        self.lp1_x = [0.0; 45];
        self.e0_synergy_rho_acc = [0.0; 7];
        self.e1_synergy_closure_power_acc = [0.0; 15];
        self.e2_synergy_closure_tripod_acc = [0.0; 15];
        self.e3_synergy_closure_ulnar_acc = [0.0; 15];
        self.n2_command_in = [0.0; 15];
        self.n3_features_filtered_in = [0.0; 8];
        self.n3_features_filtered_out = [0.0; 8];
        self.n3_features_filtered_z0 = [[[0.0; 2]; 1]; 8];
        self.n3_features_filtered_z1 = [[[0.0; 2]; 1]; 8];
        self.n3_features_filtered_w2 = [snnc_runtime::filters::Window::new(); 8];
        self.n4_features_e_in = [0.0; 8];
        self.n4_features_e_out = [0.0; 8];
        self.n5_regression_nmf_drives_in = [0.0; 2];
        self.n5_regression_nmf_drives_out = [0.0; 2];
        self.n6_regression_nmf_in = [0.0; 2];
        self.n6_regression_nmf_out = [0.0; 1];
        self.n7_regression_ae_latent_in = [0.0; 8];
        self.n7_regression_ae_latent_out = [0.0; 2];
        self.n8_regression_ae_in = [0.0; 2];
        self.n8_regression_ae_out = [0.0; 1];
        self.n10_regression_hidden_0_in = [0.0; 8];
        self.n10_regression_hidden_0_out = [0.0; 1];
        self.n11_regression_hidden_1_in = [0.0; 8];
        self.n11_regression_hidden_1_out = [0.0; 1];
        self.n12_regression_hidden_2_in = [0.0; 8];
        self.n12_regression_hidden_2_out = [0.0; 1];
        self.n13_regression_hidden_3_in = [0.0; 8];
        self.n13_regression_hidden_3_out = [0.0; 1];
        self.n14_regression_hidden_4_in = [0.0; 8];
        self.n14_regression_hidden_4_out = [0.0; 1];
        self.n9_regression_softdtw_in = [0.0; 1];
        self.n9_regression_softdtw_out = [0.0; 1];
        self.e0_synergy_rho_in = [0.0; 1];
        self.e0_synergy_rho_v = *E0_SYNERGY_RHO_V0;
        self.e0_synergy_rho_r = [0; 500];
        self.e0_synergy_rho_p = [0.0; 500];
        self.e0_synergy_rho_spk = snnc_runtime::Spikes::new();
        self.e1_synergy_closure_power_in = [0.0; 2];
        self.e1_synergy_closure_power_v = *E1_SYNERGY_CLOSURE_POWER_V0;
        self.e1_synergy_closure_power_r = [0; 400];
        self.e1_synergy_closure_power_p = [0.0; 400];
        self.e1_synergy_closure_power_spk = snnc_runtime::Spikes::new();
        self.e2_synergy_closure_tripod_in = [0.0; 2];
        self.e2_synergy_closure_tripod_v = *E2_SYNERGY_CLOSURE_TRIPOD_V0;
        self.e2_synergy_closure_tripod_r = [0; 400];
        self.e2_synergy_closure_tripod_p = [0.0; 400];
        self.e2_synergy_closure_tripod_spk = snnc_runtime::Spikes::new();
        self.e3_synergy_closure_ulnar_in = [0.0; 2];
        self.e3_synergy_closure_ulnar_v = *E3_SYNERGY_CLOSURE_ULNAR_V0;
        self.e3_synergy_closure_ulnar_r = [0; 400];
        self.e3_synergy_closure_ulnar_p = [0.0; 400];
        self.e3_synergy_closure_ulnar_spk = snnc_runtime::Spikes::new();
        self.probe0_nmf = [0.0; 1];
        self.probe1_ae = [0.0; 1];
        self.probe2_softdtw = [0.0; 1];
        self.probe3_closure = [0.0; 1];
        self.probe4_commands = [0.0; 15];
    }
    /// Steps taken since the start.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Simulated time in seconds.
    pub fn time(&self) -> f64 {
        self.steps as f64 * DT
    }
    /// Advance one step of `DT`. With the `std` feature the body runs in the
    /// version compiled for the best SIMD extension this CPU has (AVX-512,
    /// AVX2, NEON), chosen once at run time; every version computes the
    /// same bits (no FMA contraction, no reassociation).
    #[inline(never)]
    pub fn step(&mut self) -> &Outputs {
        step_body(self);
        &self.outputs
    }
    /// This step's probe values as f64, in [`PROBE_COLUMNS`] order.
    pub fn probe_values(&self, out: &mut [f64]) {
        for (o, v) in out
            .iter_mut()
            .zip(
                core::iter::empty::<&F>()
                    .chain(self.probe0_nmf.iter())
                    .chain(self.probe1_ae.iter())
                    .chain(self.probe2_softdtw.iter())
                    .chain(self.probe3_closure.iter())
                    .chain(self.probe4_commands.iter()),
            )
        {
            *o = snnc_runtime::Real::to_f64(*v);
        }
    }
    /// Probe `nmf` (Value of `regression.nmf`) this step.
    pub fn probe_nmf(&self) -> &[F; 1] {
        &self.probe0_nmf
    }
    /// Probe `ae` (Value of `regression.ae`) this step.
    pub fn probe_ae(&self) -> &[F; 1] {
        &self.probe1_ae
    }
    /// Probe `softdtw` (Value of `regression.softdtw`) this step.
    pub fn probe_softdtw(&self) -> &[F; 1] {
        &self.probe2_softdtw
    }
    /// Probe `closure` (Value of `synergy.rho`) this step.
    pub fn probe_closure(&self) -> &[F; 1] {
        &self.probe3_closure
    }
    /// Probe `commands` (Value of `command`) this step.
    pub fn probe_commands(&self) -> &[F; 15] {
        &self.probe4_commands
    }
}
#[multiversion::multiversion(
    targets(
        "x86_64+avx512f+avx512vl+avx512bw+avx512dq",
        "x86_64+avx2+fma",
        "aarch64+neon",
    )
)]
fn step_body(net: &mut Network) {
    #[multiversion::inherit_target]
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    unsafe fn lif_step_encoded<
        C: snnc_runtime::lif::Count,
        const N: usize,
        const D: usize,
        const G: usize,
        const K: usize,
        const M: usize,
    >(
        lif: &snnc_runtime::lif::Lif<F>,
        enc: &[[F; D]; N],
        bias: &[F; N],
        x: &[F; D],
        gain: &[F; G],
        s: &[F; K],
        v: &mut [F; N],
        r: &mut [C; N],
        p: &mut [F; N],
        out: &mut [F; M],
        spk: &mut snnc_runtime::Spikes<N>,
    ) {
        lif.step_encoded(enc, bias, x, gain, s, v, r, p, out, spk)
    }
    net.steps += 1;
    let t = net.steps as f64 * DT;
    // emg (node)
    {
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.inputs.emg[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C0_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c0_emg_features_filtered_w[r] = acc[r];
            }
        }
    }
    // grasp (node)
    {
        {
            let pre: [F; 1] = [net.inputs.grasp[0]];
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C18_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp0_u[3 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.grasp[1]];
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C35_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp0_u[7 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.grasp[2]];
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C52_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp0_u[11 + r] = acc[r];
            }
        }
    }
    // command (node)
    {
        net.n2_command_in = [0.0; 15];
        net.n2_command_in[0] += net.lp1_x[0];
        net.n2_command_in[1] += net.lp1_x[1];
        net.n2_command_in[2] += net.lp1_x[2];
        net.n2_command_in[3] += net.lp1_x[3];
        net.n2_command_in[4] += net.lp1_x[4];
        net.n2_command_in[5] += net.lp1_x[5];
        net.n2_command_in[6] += net.lp1_x[6];
        net.n2_command_in[7] += net.lp1_x[7];
        net.n2_command_in[8] += net.lp1_x[8];
        net.n2_command_in[9] += net.lp1_x[9];
        net.n2_command_in[10] += net.lp1_x[10];
        net.n2_command_in[11] += net.lp1_x[11];
        net.n2_command_in[12] += net.lp1_x[12];
        net.n2_command_in[13] += net.lp1_x[13];
        net.n2_command_in[14] += net.lp1_x[14];
        net.n2_command_in[0] += net.lp1_x[15];
        net.n2_command_in[1] += net.lp1_x[16];
        net.n2_command_in[2] += net.lp1_x[17];
        net.n2_command_in[3] += net.lp1_x[18];
        net.n2_command_in[4] += net.lp1_x[19];
        net.n2_command_in[5] += net.lp1_x[20];
        net.n2_command_in[6] += net.lp1_x[21];
        net.n2_command_in[7] += net.lp1_x[22];
        net.n2_command_in[8] += net.lp1_x[23];
        net.n2_command_in[9] += net.lp1_x[24];
        net.n2_command_in[10] += net.lp1_x[25];
        net.n2_command_in[11] += net.lp1_x[26];
        net.n2_command_in[12] += net.lp1_x[27];
        net.n2_command_in[13] += net.lp1_x[28];
        net.n2_command_in[14] += net.lp1_x[29];
        net.n2_command_in[0] += net.lp1_x[30];
        net.n2_command_in[1] += net.lp1_x[31];
        net.n2_command_in[2] += net.lp1_x[32];
        net.n2_command_in[3] += net.lp1_x[33];
        net.n2_command_in[4] += net.lp1_x[34];
        net.n2_command_in[5] += net.lp1_x[35];
        net.n2_command_in[6] += net.lp1_x[36];
        net.n2_command_in[7] += net.lp1_x[37];
        net.n2_command_in[8] += net.lp1_x[38];
        net.n2_command_in[9] += net.lp1_x[39];
        net.n2_command_in[10] += net.lp1_x[40];
        net.n2_command_in[11] += net.lp1_x[41];
        net.n2_command_in[12] += net.lp1_x[42];
        net.n2_command_in[13] += net.lp1_x[43];
        net.n2_command_in[14] += net.lp1_x[44];
        net.outputs.command = net.n2_command_in;
    }
    // features.filtered (node)
    {
        net.n3_features_filtered_in = [0.0; 8];
        for r in 0..8 {
            net.n3_features_filtered_in[r] += net.c0_emg_features_filtered_w[r];
        }
        for c in 0..8 {
            let mut v = net.n3_features_filtered_in[c];
            if let Some(zs) = net.n3_features_filtered_z0.get_mut(c) {
                for (s, z) in N3_FEATURES_FILTERED_BQ0.iter().zip(zs.iter_mut()) {
                    v = s.step(z, v);
                }
            }
            if let Some(zs) = net.n3_features_filtered_z1.get_mut(c) {
                for (s, z) in N3_FEATURES_FILTERED_BQ1.iter().zip(zs.iter_mut()) {
                    v = s.step(z, v);
                }
            }
            if let Some(w) = net.n3_features_filtered_w2.get_mut(c) {
                v = w.step(v, true);
            }
            net.n3_features_filtered_out[c] = v;
        }
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n3_features_filtered_out[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C1_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c1_features_filtered_features_e_w[r] = acc[r];
            }
        }
    }
    // features.e (node)
    {
        net.n4_features_e_in = [0.0; 8];
        for r in 0..8 {
            net.n4_features_e_in[r] += net.c1_features_filtered_features_e_w[r];
        }
        let x: [f64; 8] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n4_features_e_in[i],
        ));
        net.n4_features_e_out[0] = <F as snnc_runtime::Real>::from_f64(x[0]);
        net.n4_features_e_out[1] = <F as snnc_runtime::Real>::from_f64(x[1]);
        net.n4_features_e_out[2] = <F as snnc_runtime::Real>::from_f64(x[2]);
        net.n4_features_e_out[3] = <F as snnc_runtime::Real>::from_f64(x[3]);
        net.n4_features_e_out[4] = <F as snnc_runtime::Real>::from_f64(x[4]);
        net.n4_features_e_out[5] = <F as snnc_runtime::Real>::from_f64(x[5]);
        net.n4_features_e_out[6] = <F as snnc_runtime::Real>::from_f64(x[6]);
        net.n4_features_e_out[7] = <F as snnc_runtime::Real>::from_f64(x[7]);
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n4_features_e_out[r]);
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C2_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.c2_features_e_regression_nmf_drives_w[r] = acc[r];
            }
        }
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n4_features_e_out[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C4_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c4_features_e_regression_ae_latent_w[r] = acc[r];
            }
        }
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n4_features_e_out[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C6_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c6_features_e_regression_hidden_0_w[r] = acc[r];
            }
        }
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n4_features_e_out[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C8_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c8_features_e_regression_hidden_1_w[r] = acc[r];
            }
        }
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n4_features_e_out[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C10_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c10_features_e_regression_hidden_2_w[r] = acc[r];
            }
        }
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n4_features_e_out[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C12_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c12_features_e_regression_hidden_3_w[r] = acc[r];
            }
        }
        {
            let pre: [F; 8] = core::array::from_fn(|r| net.n4_features_e_out[r]);
            let mut acc = [0.0; 8];
            snnc_runtime::decode::dense(C14_COLS, &pre, &mut acc);
            for r in 0..8 {
                net.c14_features_e_regression_hidden_4_w[r] = acc[r];
            }
        }
    }
    // regression.nmf_drives (node)
    {
        net.n5_regression_nmf_drives_in = [0.0; 2];
        for r in 0..2 {
            net.n5_regression_nmf_drives_in[r]
                += net.c2_features_e_regression_nmf_drives_w[r];
        }
        let x: [f64; 2] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n5_regression_nmf_drives_in[i],
        ));
        net.n5_regression_nmf_drives_out[0] = <F as snnc_runtime::Real>::from_f64(x[0]);
        net.n5_regression_nmf_drives_out[1] = <F as snnc_runtime::Real>::from_f64(x[1]);
        {
            let pre: [F; 2] = core::array::from_fn(|r| {
                net.n5_regression_nmf_drives_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C3_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.c3_regression_nmf_drives_regression_nmf_w[r] = acc[r];
            }
        }
    }
    // regression.nmf (node)
    {
        net.n6_regression_nmf_in = [0.0; 2];
        for r in 0..2 {
            net.n6_regression_nmf_in[r]
                += net.c3_regression_nmf_drives_regression_nmf_w[r];
        }
        let x: [f64; 2] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n6_regression_nmf_in[i],
        ));
        net.n6_regression_nmf_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::min(f64::max(((1.0f64 * x[1]) - (0.5f64 * x[0])), 0.0f64), 1.0f64),
        );
    }
    // regression.ae_latent (node)
    {
        net.n7_regression_ae_latent_in = [0.0; 8];
        for r in 0..8 {
            net.n7_regression_ae_latent_in[r]
                += net.c4_features_e_regression_ae_latent_w[r];
        }
        let x: [f64; 8] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n7_regression_ae_latent_in[i],
        ));
        net.n7_regression_ae_latent_out[0] = <F as snnc_runtime::Real>::from_f64(
            (1.0f64
                / (1.0f64
                    + libm::exp(
                        (-(((((((((1.5694f64 * x[0]) + (1.8818f64 * x[1]))
                            + (1.5262f64 * x[2])) + (0.5818f64 * x[3]))
                            + ((-0.7292f64) * x[4])) + ((-1.1453f64) * x[5]))
                            + ((-0.837f64) * x[6])) + (0.2165f64 * x[7]))
                            + (-1.0392f64))),
                    ))),
        );
        net.n7_regression_ae_latent_out[1] = <F as snnc_runtime::Real>::from_f64(
            (1.0f64
                / (1.0f64
                    + libm::exp(
                        (-((((((((((-0.5629f64) * x[0]) + ((-0.8406f64) * x[1]))
                            + ((-0.7217f64) * x[2])) + (0.0573f64 * x[3]))
                            + (1.6643f64 * x[4])) + (2.1662f64 * x[5]))
                            + (1.8013f64 * x[6])) + (0.7094f64 * x[7])) + (-0.9729f64))),
                    ))),
        );
        {
            let pre: [F; 2] = core::array::from_fn(|r| {
                net.n7_regression_ae_latent_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C5_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.c5_regression_ae_latent_regression_ae_w[r] = acc[r];
            }
        }
    }
    // regression.ae (node)
    {
        net.n8_regression_ae_in = [0.0; 2];
        for r in 0..2 {
            net.n8_regression_ae_in[r] += net.c5_regression_ae_latent_regression_ae_w[r];
        }
        let x: [f64; 2] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n8_regression_ae_in[i],
        ));
        net.n8_regression_ae_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::min(f64::max(((1.6f64 * (x[1] - x[0])) + 0.1f64), 0.0f64), 1.0f64),
        );
    }
    // regression.hidden[0] (node)
    {
        net.n10_regression_hidden_0_in = [0.0; 8];
        for r in 0..8 {
            net.n10_regression_hidden_0_in[r]
                += net.c6_features_e_regression_hidden_0_w[r];
        }
        let x: [f64; 8] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n10_regression_hidden_0_in[i],
        ));
        net.n10_regression_hidden_0_out[0] = <F as snnc_runtime::Real>::from_f64(
            libm::tanh(
                ((((((((((-0.2887f64) * x[0]) + ((-0.4507f64) * x[1]))
                    + ((-0.3899f64) * x[2])) + (0.1596f64 * x[3])) + (1.1345f64 * x[4]))
                    + (1.3994f64 * x[5])) + (1.2404f64 * x[6])) + (0.495f64 * x[7]))
                    + 0.0395f64),
            ),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n10_regression_hidden_0_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C7_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c7_regression_hidden_0_regression_softdtw_w[r] = acc[r];
            }
        }
    }
    // regression.hidden[1] (node)
    {
        net.n11_regression_hidden_1_in = [0.0; 8];
        for r in 0..8 {
            net.n11_regression_hidden_1_in[r]
                += net.c8_features_e_regression_hidden_1_w[r];
        }
        let x: [f64; 8] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n11_regression_hidden_1_in[i],
        ));
        net.n11_regression_hidden_1_out[0] = <F as snnc_runtime::Real>::from_f64(
            libm::tanh(
                (((((((((1.1034f64 * x[0]) + (1.2585f64 * x[1])) + (1.0541f64 * x[2]))
                    + (0.4042f64 * x[3])) + ((-0.3664f64) * x[4]))
                    + ((-0.5593f64) * x[5])) + ((-0.3576f64) * x[6]))
                    + (0.1619f64 * x[7])) + (-0.0679f64)),
            ),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n11_regression_hidden_1_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C9_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c9_regression_hidden_1_regression_softdtw_w[r] = acc[r];
            }
        }
    }
    // regression.hidden[2] (node)
    {
        net.n12_regression_hidden_2_in = [0.0; 8];
        for r in 0..8 {
            net.n12_regression_hidden_2_in[r]
                += net.c10_features_e_regression_hidden_2_w[r];
        }
        let x: [f64; 8] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n12_regression_hidden_2_in[i],
        ));
        net.n12_regression_hidden_2_out[0] = <F as snnc_runtime::Real>::from_f64(
            libm::tanh(
                ((((((((((-0.3485f64) * x[0]) + ((-0.0377f64) * x[1]))
                    + ((-0.5524f64) * x[2])) + ((-0.3657f64) * x[3]))
                    + (0.5594f64 * x[4])) + (0.2442f64 * x[5])) + (0.5645f64 * x[6]))
                    + (0.0299f64 * x[7])) + 0.0037f64),
            ),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n12_regression_hidden_2_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C11_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c11_regression_hidden_2_regression_softdtw_w[r] = acc[r];
            }
        }
    }
    // regression.hidden[3] (node)
    {
        net.n13_regression_hidden_3_in = [0.0; 8];
        for r in 0..8 {
            net.n13_regression_hidden_3_in[r]
                += net.c12_features_e_regression_hidden_3_w[r];
        }
        let x: [f64; 8] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n13_regression_hidden_3_in[i],
        ));
        net.n13_regression_hidden_3_out[0] = <F as snnc_runtime::Real>::from_f64(
            libm::tanh(
                ((((((((((-0.1518f64) * x[0]) + ((-0.1984f64) * x[1]))
                    + (0.1147f64 * x[2])) + (0.1916f64 * x[3])) + (0.3139f64 * x[4]))
                    + (0.0221f64 * x[5])) + (0.0217f64 * x[6])) + (0.5182f64 * x[7]))
                    + 0.1368f64),
            ),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n13_regression_hidden_3_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C13_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c13_regression_hidden_3_regression_softdtw_w[r] = acc[r];
            }
        }
    }
    // regression.hidden[4] (node)
    {
        net.n14_regression_hidden_4_in = [0.0; 8];
        for r in 0..8 {
            net.n14_regression_hidden_4_in[r]
                += net.c14_features_e_regression_hidden_4_w[r];
        }
        let x: [f64; 8] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n14_regression_hidden_4_in[i],
        ));
        net.n14_regression_hidden_4_out[0] = <F as snnc_runtime::Real>::from_f64(
            libm::tanh(
                (((((((((0.2197f64 * x[0]) + ((-0.5355f64) * x[1]))
                    + ((-0.0934f64) * x[2])) + ((-0.419f64) * x[3]))
                    + ((-0.1722f64) * x[4])) + ((-0.1648f64) * x[5]))
                    + (0.1893f64 * x[6])) + ((-0.3979f64) * x[7])) + (-0.0201f64)),
            ),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n14_regression_hidden_4_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C15_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c15_regression_hidden_4_regression_softdtw_w[r] = acc[r];
            }
        }
    }
    // regression.softdtw (node)
    {
        net.n9_regression_softdtw_in = [0.0; 1];
        for r in 0..1 {
            net.n9_regression_softdtw_in[r]
                += net.c7_regression_hidden_0_regression_softdtw_w[r];
        }
        for r in 0..1 {
            net.n9_regression_softdtw_in[r]
                += net.c9_regression_hidden_1_regression_softdtw_w[r];
        }
        for r in 0..1 {
            net.n9_regression_softdtw_in[r]
                += net.c11_regression_hidden_2_regression_softdtw_w[r];
        }
        for r in 0..1 {
            net.n9_regression_softdtw_in[r]
                += net.c13_regression_hidden_3_regression_softdtw_w[r];
        }
        for r in 0..1 {
            net.n9_regression_softdtw_in[r]
                += net.c15_regression_hidden_4_regression_softdtw_w[r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n9_regression_softdtw_in[i],
        ));
        net.n9_regression_softdtw_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::min(f64::max((x[0] + 0.3f64), 0.0f64), 1.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| net.n9_regression_softdtw_out[r]);
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C16_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[r] = acc[r];
            }
        }
    }
    // synergy.rho (ensemble, 500 neurons)
    {
        net.e0_synergy_rho_in = [0.0; 1];
        for r in 0..1 {
            net.e0_synergy_rho_in[r] += net.lp0_x[r];
        }
        unsafe {
            lif_step_encoded(
                &E0_SYNERGY_RHO_LIF,
                E0_SYNERGY_RHO_ENC,
                E0_SYNERGY_RHO_BIAS,
                &net.e0_synergy_rho_in,
                &[],
                &[],
                &mut net.e0_synergy_rho_v,
                &mut net.e0_synergy_rho_r,
                &mut net.e0_synergy_rho_p,
                &mut [],
                &mut net.e0_synergy_rho_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E0_SYNERGY_RHO_COLS,
            &net.e0_synergy_rho_spk,
            &mut net.e0_synergy_rho_acc,
        );
        for r in 0..2 {
            net.lp0_u[1 + r] = net.e0_synergy_rho_acc[r];
        }
        for r in 0..2 {
            net.lp0_u[5 + r] = net.e0_synergy_rho_acc[2 + r];
        }
        for r in 0..2 {
            net.lp0_u[9 + r] = net.e0_synergy_rho_acc[4 + r];
        }
    }
    // synergy.closure[power] (ensemble, 400 neurons)
    {
        net.e1_synergy_closure_power_in = [0.0; 2];
        for r in 0..2 {
            net.e1_synergy_closure_power_in[r] += net.lp0_x[1 + r];
        }
        for r in 0..2 {
            net.e1_synergy_closure_power_in[r] += net.lp0_x[3 + r];
        }
        unsafe {
            lif_step_encoded(
                &E1_SYNERGY_CLOSURE_POWER_LIF,
                E1_SYNERGY_CLOSURE_POWER_ENC,
                E1_SYNERGY_CLOSURE_POWER_BIAS,
                &net.e1_synergy_closure_power_in,
                &[],
                &[],
                &mut net.e1_synergy_closure_power_v,
                &mut net.e1_synergy_closure_power_r,
                &mut net.e1_synergy_closure_power_p,
                &mut [],
                &mut net.e1_synergy_closure_power_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E1_SYNERGY_CLOSURE_POWER_COLS,
            &net.e1_synergy_closure_power_spk,
            &mut net.e1_synergy_closure_power_acc,
        );
        for r in 0..1 {
            net.lp1_u[r] = net.e1_synergy_closure_power_acc[r];
        }
        for r in 0..1 {
            net.lp1_u[1 + r] = net.e1_synergy_closure_power_acc[1 + r];
        }
        for r in 0..1 {
            net.lp1_u[2 + r] = net.e1_synergy_closure_power_acc[2 + r];
        }
        for r in 0..1 {
            net.lp1_u[3 + r] = net.e1_synergy_closure_power_acc[3 + r];
        }
        for r in 0..1 {
            net.lp1_u[4 + r] = net.e1_synergy_closure_power_acc[4 + r];
        }
        for r in 0..1 {
            net.lp1_u[5 + r] = net.e1_synergy_closure_power_acc[5 + r];
        }
        for r in 0..1 {
            net.lp1_u[6 + r] = net.e1_synergy_closure_power_acc[6 + r];
        }
        for r in 0..1 {
            net.lp1_u[7 + r] = net.e1_synergy_closure_power_acc[7 + r];
        }
        for r in 0..1 {
            net.lp1_u[8 + r] = net.e1_synergy_closure_power_acc[8 + r];
        }
        for r in 0..1 {
            net.lp1_u[9 + r] = net.e1_synergy_closure_power_acc[9 + r];
        }
        for r in 0..1 {
            net.lp1_u[10 + r] = net.e1_synergy_closure_power_acc[10 + r];
        }
        for r in 0..1 {
            net.lp1_u[11 + r] = net.e1_synergy_closure_power_acc[11 + r];
        }
        for r in 0..1 {
            net.lp1_u[12 + r] = net.e1_synergy_closure_power_acc[12 + r];
        }
        for r in 0..1 {
            net.lp1_u[13 + r] = net.e1_synergy_closure_power_acc[13 + r];
        }
        for r in 0..1 {
            net.lp1_u[14 + r] = net.e1_synergy_closure_power_acc[14 + r];
        }
    }
    // synergy.closure[tripod] (ensemble, 400 neurons)
    {
        net.e2_synergy_closure_tripod_in = [0.0; 2];
        for r in 0..2 {
            net.e2_synergy_closure_tripod_in[r] += net.lp0_x[5 + r];
        }
        for r in 0..2 {
            net.e2_synergy_closure_tripod_in[r] += net.lp0_x[7 + r];
        }
        unsafe {
            lif_step_encoded(
                &E2_SYNERGY_CLOSURE_TRIPOD_LIF,
                E2_SYNERGY_CLOSURE_TRIPOD_ENC,
                E2_SYNERGY_CLOSURE_TRIPOD_BIAS,
                &net.e2_synergy_closure_tripod_in,
                &[],
                &[],
                &mut net.e2_synergy_closure_tripod_v,
                &mut net.e2_synergy_closure_tripod_r,
                &mut net.e2_synergy_closure_tripod_p,
                &mut [],
                &mut net.e2_synergy_closure_tripod_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E2_SYNERGY_CLOSURE_TRIPOD_COLS,
            &net.e2_synergy_closure_tripod_spk,
            &mut net.e2_synergy_closure_tripod_acc,
        );
        for r in 0..1 {
            net.lp1_u[15 + r] = net.e2_synergy_closure_tripod_acc[r];
        }
        for r in 0..1 {
            net.lp1_u[16 + r] = net.e2_synergy_closure_tripod_acc[1 + r];
        }
        for r in 0..1 {
            net.lp1_u[17 + r] = net.e2_synergy_closure_tripod_acc[2 + r];
        }
        for r in 0..1 {
            net.lp1_u[18 + r] = net.e2_synergy_closure_tripod_acc[3 + r];
        }
        for r in 0..1 {
            net.lp1_u[19 + r] = net.e2_synergy_closure_tripod_acc[4 + r];
        }
        for r in 0..1 {
            net.lp1_u[20 + r] = net.e2_synergy_closure_tripod_acc[5 + r];
        }
        for r in 0..1 {
            net.lp1_u[21 + r] = net.e2_synergy_closure_tripod_acc[6 + r];
        }
        for r in 0..1 {
            net.lp1_u[22 + r] = net.e2_synergy_closure_tripod_acc[7 + r];
        }
        for r in 0..1 {
            net.lp1_u[23 + r] = net.e2_synergy_closure_tripod_acc[8 + r];
        }
        for r in 0..1 {
            net.lp1_u[24 + r] = net.e2_synergy_closure_tripod_acc[9 + r];
        }
        for r in 0..1 {
            net.lp1_u[25 + r] = net.e2_synergy_closure_tripod_acc[10 + r];
        }
        for r in 0..1 {
            net.lp1_u[26 + r] = net.e2_synergy_closure_tripod_acc[11 + r];
        }
        for r in 0..1 {
            net.lp1_u[27 + r] = net.e2_synergy_closure_tripod_acc[12 + r];
        }
        for r in 0..1 {
            net.lp1_u[28 + r] = net.e2_synergy_closure_tripod_acc[13 + r];
        }
        for r in 0..1 {
            net.lp1_u[29 + r] = net.e2_synergy_closure_tripod_acc[14 + r];
        }
    }
    // synergy.closure[ulnar] (ensemble, 400 neurons)
    {
        net.e3_synergy_closure_ulnar_in = [0.0; 2];
        for r in 0..2 {
            net.e3_synergy_closure_ulnar_in[r] += net.lp0_x[9 + r];
        }
        for r in 0..2 {
            net.e3_synergy_closure_ulnar_in[r] += net.lp0_x[11 + r];
        }
        unsafe {
            lif_step_encoded(
                &E3_SYNERGY_CLOSURE_ULNAR_LIF,
                E3_SYNERGY_CLOSURE_ULNAR_ENC,
                E3_SYNERGY_CLOSURE_ULNAR_BIAS,
                &net.e3_synergy_closure_ulnar_in,
                &[],
                &[],
                &mut net.e3_synergy_closure_ulnar_v,
                &mut net.e3_synergy_closure_ulnar_r,
                &mut net.e3_synergy_closure_ulnar_p,
                &mut [],
                &mut net.e3_synergy_closure_ulnar_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E3_SYNERGY_CLOSURE_ULNAR_COLS,
            &net.e3_synergy_closure_ulnar_spk,
            &mut net.e3_synergy_closure_ulnar_acc,
        );
        for r in 0..1 {
            net.lp1_u[30 + r] = net.e3_synergy_closure_ulnar_acc[r];
        }
        for r in 0..1 {
            net.lp1_u[31 + r] = net.e3_synergy_closure_ulnar_acc[1 + r];
        }
        for r in 0..1 {
            net.lp1_u[32 + r] = net.e3_synergy_closure_ulnar_acc[2 + r];
        }
        for r in 0..1 {
            net.lp1_u[33 + r] = net.e3_synergy_closure_ulnar_acc[3 + r];
        }
        for r in 0..1 {
            net.lp1_u[34 + r] = net.e3_synergy_closure_ulnar_acc[4 + r];
        }
        for r in 0..1 {
            net.lp1_u[35 + r] = net.e3_synergy_closure_ulnar_acc[5 + r];
        }
        for r in 0..1 {
            net.lp1_u[36 + r] = net.e3_synergy_closure_ulnar_acc[6 + r];
        }
        for r in 0..1 {
            net.lp1_u[37 + r] = net.e3_synergy_closure_ulnar_acc[7 + r];
        }
        for r in 0..1 {
            net.lp1_u[38 + r] = net.e3_synergy_closure_ulnar_acc[8 + r];
        }
        for r in 0..1 {
            net.lp1_u[39 + r] = net.e3_synergy_closure_ulnar_acc[9 + r];
        }
        for r in 0..1 {
            net.lp1_u[40 + r] = net.e3_synergy_closure_ulnar_acc[10 + r];
        }
        for r in 0..1 {
            net.lp1_u[41 + r] = net.e3_synergy_closure_ulnar_acc[11 + r];
        }
        for r in 0..1 {
            net.lp1_u[42 + r] = net.e3_synergy_closure_ulnar_acc[12 + r];
        }
        for r in 0..1 {
            net.lp1_u[43 + r] = net.e3_synergy_closure_ulnar_acc[13 + r];
        }
        for r in 0..1 {
            net.lp1_u[44 + r] = net.e3_synergy_closure_ulnar_acc[14 + r];
        }
    }
    snnc_runtime::synapse::lowpass(
        0.951229424500714f64,
        0.04877057549928599f64,
        &mut net.lp1_x,
        &net.lp1_u,
    );
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.lp0_x,
        &net.lp0_u,
    );
    // probe `nmf`
    {
        let raw: [F; 1] = core::array::from_fn(|r| net.n6_regression_nmf_out[r]);
        net.probe0_nmf = raw;
    }
    // probe `ae`
    {
        let raw: [F; 1] = core::array::from_fn(|r| net.n8_regression_ae_out[r]);
        net.probe1_ae = raw;
    }
    // probe `softdtw`
    {
        let raw: [F; 1] = core::array::from_fn(|r| net.n9_regression_softdtw_out[r]);
        net.probe2_softdtw = raw;
    }
    // probe `closure`
    {
        let raw: [F; 1] = core::array::from_fn(|r| net.e0_synergy_rho_acc[6 + r]);
        net.probe3_closure = raw;
    }
    // probe `commands`
    {
        let raw: [F; 15] = core::array::from_fn(|r| net.outputs.command[r]);
        net.probe4_commands = raw;
    }
}
impl snnc_runtime::Model for Network {
    const NAME: &'static str = NAME;
    const DT: f64 = DT;
    const NEURONS: usize = 1700;
    const INPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 0,
            label: None,
        },
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 1,
            label: None,
        },
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 2,
            label: None,
        },
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 3,
            label: None,
        },
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 4,
            label: None,
        },
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 5,
            label: None,
        },
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 6,
            label: None,
        },
        snnc_runtime::Channel {
            input: "emg",
            size: 8,
            index: 7,
            label: None,
        },
        snnc_runtime::Channel {
            input: "grasp",
            size: 3,
            index: 0,
            label: Some("power"),
        },
        snnc_runtime::Channel {
            input: "grasp",
            size: 3,
            index: 1,
            label: Some("tripod"),
        },
        snnc_runtime::Channel {
            input: "grasp",
            size: 3,
            index: 2,
            label: Some("ulnar"),
        },
    ];
    const OUTPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 0,
            label: Some("thumb_rotation"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 1,
            label: Some("thumb_mcp"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 2,
            label: Some("thumb_ip"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 3,
            label: Some("index_abduction"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 4,
            label: Some("index_mcp"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 5,
            label: Some("index_pip"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 6,
            label: Some("middle_abduction"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 7,
            label: Some("middle_mcp"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 8,
            label: Some("middle_pip"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 9,
            label: Some("ring_abduction"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 10,
            label: Some("ring_mcp"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 11,
            label: Some("ring_pip"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 12,
            label: Some("little_abduction"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 13,
            label: Some("little_mcp"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 15,
            index: 14,
            label: Some("little_pip"),
        },
    ];
    const INPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "emg",
            size: 8,
            labels: &[],
            meta: &[
                ("ros_topic", "/gforce/emg"),
                ("ros_field", "data"),
                ("ros_type", "std_msgs/Float64MultiArray"),
                ("description", "raw 8-channel sEMG of the gForcePro armband at 1 kHz"),
            ],
        },
        snnc_runtime::Port {
            name: "grasp",
            size: 3,
            labels: &["power", "tripod", "ulnar"],
            meta: &[
                ("ros_topic", "/semg_regression/grasp"),
                ("ros_field", "data"),
                ("ros_type", "std_msgs/Float64MultiArray"),
                (
                    "description",
                    "one-hot: which grasp's synergy maps the closure to the joints",
                ),
            ],
        },
    ];
    const OUTPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "command",
            size: 15,
            labels: &[
                "thumb_rotation",
                "thumb_mcp",
                "thumb_ip",
                "index_abduction",
                "index_mcp",
                "index_pip",
                "middle_abduction",
                "middle_mcp",
                "middle_pip",
                "ring_abduction",
                "ring_mcp",
                "ring_pip",
                "little_abduction",
                "little_mcp",
                "little_pip",
            ],
            meta: &[
                ("ros_topic", "/ub_hand/joint_trajectory"),
                ("ros_field", "positions"),
                ("ros_type", "trajectory_msgs/JointTrajectory"),
            ],
        },
    ];
    const PARAMS: &'static [snnc_runtime::Param] = &[];
    const PROBE_COLUMNS: &'static [&'static str] = &PROBE_COLUMNS;
    fn reset(&mut self) {
        Network::reset(self)
    }
    fn init(&mut self) {
        Network::reset(self);
        self.params = Params::DEFAULT;
    }
    fn set_channel(&mut self, ch: usize, value: f64) {
        match ch {
            c if c < 8 => {
                if let Some(x) = self.inputs.emg.get_mut(c - 0) {
                    *x = <F as snnc_runtime::Real>::from_f64(value);
                }
            }
            c if c < 11 => {
                if let Some(x) = self.inputs.grasp.get_mut(c - 8) {
                    *x = <F as snnc_runtime::Real>::from_f64(value);
                }
            }
            _ => {}
        }
    }
    fn set_param(&mut self, i: usize, value: f64) {
        let Some(v) = Self::PARAMS.get(i).and_then(|p| p.clamp(value)) else { return };
        match i {
            _ => {}
        }
    }
    fn advance(&mut self) {
        self.step();
    }
    fn spikes(&self) -> usize {
        let lists: [usize; 4] = [
            self.e0_synergy_rho_spk.len(),
            self.e1_synergy_closure_power_spk.len(),
            self.e2_synergy_closure_tripod_spk.len(),
            self.e3_synergy_closure_ulnar_spk.len(),
        ];
        lists.into_iter().sum()
    }
    fn output_values(&self, out: &mut [f64]) {
        for (o, v) in out
            .iter_mut()
            .zip(core::iter::empty::<&F>().chain(self.outputs.command.iter()))
        {
            *o = snnc_runtime::Real::to_f64(*v);
        }
    }
    fn probe_values(&self, out: &mut [f64]) {
        Network::probe_values(self, out)
    }
}
