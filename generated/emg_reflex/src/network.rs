/// The precision this network was compiled for.
pub type F = f64;
/// Step in seconds.
pub const DT: f64 = 0.001f64;
/// The model's name.
pub const NAME: &str = "emg_reflex";
/// Probe CSV columns after `t`, in the order of [`Network::probe_values`].
pub const PROBE_COLUMNS: [&str; 17] = [
    "classification.cls[0]",
    "classification.cls[1]",
    "classification.cls[2]",
    "classification.cls[3]",
    "classification.cls[4]",
    "hand_activation[0]",
    "hand_activation[1]",
    "hand_activation[2]",
    "hand_activation[3]",
    "hand_activation[4]",
    "commands[0]",
    "commands[1]",
    "commands[2]",
    "commands[3]",
    "commands[4]",
    "commands[5]",
    "commands[6]",
];
#[cfg(target_endian = "big")]
compile_error!("the constant pool is little-endian");
static BLOB: snnc_runtime::blob::Aligned<[u8; 421312]> = snnc_runtime::blob::Aligned(
    *include_bytes!("constants.bin"),
);
/// Fused outgoing columns of `classification.emg_in` (spike height folded in).
static E0_CLASSIFICATION_EMG_IN_COLS: &[[F; 5]; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(0) as *const [[F; 5]; 800])
};
/// Fused outgoing columns of `classification.cls` (spike height folded in).
static E1_CLASSIFICATION_CLS_COLS: &[[F; 10]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(32000) as *const [[F; 10]; 500])
};
/// Fused outgoing columns of `classification.refined` (spike height folded in).
static E2_CLASSIFICATION_REFINED_COLS: &[[F; 5]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(72000) as *const [[F; 5]; 500])
};
/// Fused outgoing columns of `classification.hand` (spike height folded in).
static E3_CLASSIFICATION_HAND_COLS: &[[F; 10]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(92032) as *const [[F; 10]; 500])
};
/// Fused outgoing columns of `reflexes.finger[thumb]` (spike height folded in).
static E4_REFLEXES_FINGER_THUMB_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(132032) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.osc[thumb].osc` (spike height folded in).
static E5_REFLEXES_OSC_THUMB_OSC_COLS: &[[F; 5]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(133632) as *const [[F; 5]; 200])
};
/// Fused outgoing columns of `reflexes.primitive[thumb]` (spike height folded in).
static E6_REFLEXES_PRIMITIVE_THUMB_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(141632) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.finger[index]` (spike height folded in).
static E7_REFLEXES_FINGER_INDEX_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(143232) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.osc[index].osc` (spike height folded in).
static E8_REFLEXES_OSC_INDEX_OSC_COLS: &[[F; 5]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(144832) as *const [[F; 5]; 200])
};
/// Fused outgoing columns of `reflexes.primitive[index]` (spike height folded in).
static E9_REFLEXES_PRIMITIVE_INDEX_COLS: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(152832) as *const [[F; 2]; 200])
};
/// Fused outgoing columns of `reflexes.finger[middle]` (spike height folded in).
static E10_REFLEXES_FINGER_MIDDLE_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(156032) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.osc[middle].osc` (spike height folded in).
static E11_REFLEXES_OSC_MIDDLE_OSC_COLS: &[[F; 5]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(157632) as *const [[F; 5]; 200])
};
/// Fused outgoing columns of `reflexes.primitive[middle]` (spike height folded in).
static E12_REFLEXES_PRIMITIVE_MIDDLE_COLS: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(165632) as *const [[F; 2]; 200])
};
/// Fused outgoing columns of `reflexes.finger[ring]` (spike height folded in).
static E13_REFLEXES_FINGER_RING_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(168832) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.osc[ring].osc` (spike height folded in).
static E14_REFLEXES_OSC_RING_OSC_COLS: &[[F; 5]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(170432) as *const [[F; 5]; 200])
};
/// Fused outgoing columns of `reflexes.primitive[ring]` (spike height folded in).
static E15_REFLEXES_PRIMITIVE_RING_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(178432) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.finger[pinky]` (spike height folded in).
static E16_REFLEXES_FINGER_PINKY_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(180032) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.osc[pinky].osc` (spike height folded in).
static E17_REFLEXES_OSC_PINKY_OSC_COLS: &[[F; 5]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(181632) as *const [[F; 5]; 200])
};
/// Fused outgoing columns of `reflexes.primitive[pinky]` (spike height folded in).
static E18_REFLEXES_PRIMITIVE_PINKY_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(189632) as *const [[F; 1]; 200])
};
/// Weights of `emg -> classification.emg_in` (by pre column).
static C0_COLS: &[[F; 8]; 8] = unsafe {
    &*(BLOB.0.as_ptr().add(191232) as *const [[F; 8]; 8])
};
/// Weights of `reflexes.osc[thumb].start -> reflexes.osc[thumb].kick` (by pre column).
static C10_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(191744) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[thumb].start -> reflexes.osc[thumb].kick #2` (by pre column).
static C11_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(191808) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[thumb].u -> reflexes.primitive[thumb]` (by pre column).
static C17_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(191872) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[thumb].kick -> reflexes.osc[thumb].osc` (by pre column).
static C12_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(191936) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.osc[index].start -> reflexes.osc[index].kick` (by pre column).
static C21_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192000) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[index].start -> reflexes.osc[index].kick #2` (by pre column).
static C22_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192064) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[index].u -> reflexes.primitive[index]` (by pre column).
static C28_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192128) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[index].kick -> reflexes.osc[index].osc` (by pre column).
static C23_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192192) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.osc[middle].start -> reflexes.osc[middle].kick` (by pre column).
static C32_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192256) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[middle].start -> reflexes.osc[middle].kick #2` (by pre column).
static C33_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192320) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[middle].u -> reflexes.primitive[middle]` (by pre column).
static C39_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192384) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[middle].kick -> reflexes.osc[middle].osc` (by pre column).
static C34_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192448) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.osc[ring].start -> reflexes.osc[ring].kick` (by pre column).
static C43_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192512) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[ring].start -> reflexes.osc[ring].kick #2` (by pre column).
static C44_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192576) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[ring].u -> reflexes.primitive[ring]` (by pre column).
static C50_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192640) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[ring].kick -> reflexes.osc[ring].osc` (by pre column).
static C45_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192704) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.osc[pinky].start -> reflexes.osc[pinky].kick` (by pre column).
static C54_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192768) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[pinky].start -> reflexes.osc[pinky].kick #2` (by pre column).
static C55_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192832) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[pinky].u -> reflexes.primitive[pinky]` (by pre column).
static C61_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192896) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.osc[pinky].kick -> reflexes.osc[pinky].osc` (by pre column).
static C56_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(192960) as *const [[F; 2]; 1])
};
/// Scaled encoders (gain / radius) of `classification.emg_in`.
static E0_CLASSIFICATION_EMG_IN_ENC: &[[F; 8]; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(193024) as *const [[F; 8]; 800])
};
/// Bias currents of `classification.emg_in`.
static E0_CLASSIFICATION_EMG_IN_BIAS: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(244224) as *const [F; 800])
};
/// Initial voltages of `classification.emg_in`.
static E0_CLASSIFICATION_EMG_IN_V0: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(250624) as *const [F; 800])
};
const E0_CLASSIFICATION_EMG_IN_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.2563765694682846e-23f64,
    quiet_s: 1.526628769582658e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.9572791736126999f64,
        level: (-1.2987853607039097f64),
        slack: 7.105427357601002e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `classification.cls`.
static E1_CLASSIFICATION_CLS_ENC: &[[F; 5]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(257024) as *const [[F; 5]; 500])
};
/// Bias currents of `classification.cls`.
static E1_CLASSIFICATION_CLS_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(277056) as *const [F; 500])
};
/// Initial voltages of `classification.cls`.
static E1_CLASSIFICATION_CLS_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(281088) as *const [F; 500])
};
const E1_CLASSIFICATION_CLS_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 3.3443771857086136e-23f64,
    quiet_s: 1.499542773662134e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.9872019681688642f64,
        level: (-1.2572060881938447f64),
        slack: 5.773159728050814e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `classification.refined`.
static E2_CLASSIFICATION_REFINED_ENC: &[[F; 5]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(285120) as *const [[F; 5]; 500])
};
/// Bias currents of `classification.refined`.
static E2_CLASSIFICATION_REFINED_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(305152) as *const [F; 500])
};
/// Initial voltages of `classification.refined`.
static E2_CLASSIFICATION_REFINED_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(309184) as *const [F; 500])
};
const E2_CLASSIFICATION_REFINED_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 8.097525271080746e-25f64,
    quiet_s: 4.807505983372034e-22f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.9964854913179398f64,
        level: (-1.250354140889476f64),
        slack: 5.773159728050814e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `classification.hand`.
static E3_CLASSIFICATION_HAND_ENC: &[[F; 5]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(313216) as *const [[F; 5]; 500])
};
/// Bias currents of `classification.hand`.
static E3_CLASSIFICATION_HAND_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(333248) as *const [F; 500])
};
/// Initial voltages of `classification.hand`.
static E3_CLASSIFICATION_HAND_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(337280) as *const [F; 500])
};
const E3_CLASSIFICATION_HAND_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.323569056643329e-23f64,
    quiet_s: 5.907645101518684e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.9870755088345893f64,
        level: (-1.286807028610193f64),
        slack: 5.773159728050814e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.finger[thumb]`.
static E4_REFLEXES_FINGER_THUMB_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(341312) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.finger[thumb]`.
static E4_REFLEXES_FINGER_THUMB_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(342912) as *const [F; 200])
};
/// Initial voltages of `reflexes.finger[thumb]`.
static E4_REFLEXES_FINGER_THUMB_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(344512) as *const [F; 200])
};
const E4_REFLEXES_FINGER_THUMB_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.3358339844059208e-22f64,
    quiet_s: 3.4066081197312345e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2719739882908918f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.osc[thumb].osc`.
static E5_REFLEXES_OSC_THUMB_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(346112) as *const [[F; 2]; 200])
};
/// Bias currents of `reflexes.osc[thumb].osc`.
static E5_REFLEXES_OSC_THUMB_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(349312) as *const [F; 200])
};
/// Initial voltages of `reflexes.osc[thumb].osc`.
static E5_REFLEXES_OSC_THUMB_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(350912) as *const [F; 200])
};
const E5_REFLEXES_OSC_THUMB_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.453979811178759e-22f64,
    quiet_s: 2.7380984369512217e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8332400774752375f64,
        level: (-1.1907271747151251f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.primitive[thumb]`.
static E6_REFLEXES_PRIMITIVE_THUMB_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(352512) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.primitive[thumb]`.
static E6_REFLEXES_PRIMITIVE_THUMB_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(354112) as *const [F; 200])
};
/// Initial voltages of `reflexes.primitive[thumb]`.
static E6_REFLEXES_PRIMITIVE_THUMB_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(355712) as *const [F; 200])
};
const E6_REFLEXES_PRIMITIVE_THUMB_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 6.722886178031889e-23f64,
    quiet_s: 2.227016743609381e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.197494969708023f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.finger[index]`.
static E7_REFLEXES_FINGER_INDEX_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(357312) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.finger[index]`.
static E7_REFLEXES_FINGER_INDEX_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(358912) as *const [F; 200])
};
/// Initial voltages of `reflexes.finger[index]`.
static E7_REFLEXES_FINGER_INDEX_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(360512) as *const [F; 200])
};
const E7_REFLEXES_FINGER_INDEX_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 3.22395153641396e-23f64,
    quiet_s: 6.2278303429421686e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.279391392625599f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.osc[index].osc`.
static E8_REFLEXES_OSC_INDEX_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(362112) as *const [[F; 2]; 200])
};
/// Bias currents of `reflexes.osc[index].osc`.
static E8_REFLEXES_OSC_INDEX_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(365312) as *const [F; 200])
};
/// Initial voltages of `reflexes.osc[index].osc`.
static E8_REFLEXES_OSC_INDEX_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(366912) as *const [F; 200])
};
const E8_REFLEXES_OSC_INDEX_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.721434827149288e-23f64,
    quiet_s: 1.668933131148825e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8333197021495456f64,
        level: (-1.2853672491411454f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.primitive[index]`.
static E9_REFLEXES_PRIMITIVE_INDEX_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(368512) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.primitive[index]`.
static E9_REFLEXES_PRIMITIVE_INDEX_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(370112) as *const [F; 200])
};
/// Initial voltages of `reflexes.primitive[index]`.
static E9_REFLEXES_PRIMITIVE_INDEX_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(371712) as *const [F; 200])
};
const E9_REFLEXES_PRIMITIVE_INDEX_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.666243812382118e-23f64,
    quiet_s: 1.6289488329884447e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.1975445184917306f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.finger[middle]`.
static E10_REFLEXES_FINGER_MIDDLE_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(373312) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.finger[middle]`.
static E10_REFLEXES_FINGER_MIDDLE_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(374912) as *const [F; 200])
};
/// Initial voltages of `reflexes.finger[middle]`.
static E10_REFLEXES_FINGER_MIDDLE_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(376512) as *const [F; 200])
};
const E10_REFLEXES_FINGER_MIDDLE_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 8.508979327759439e-23f64,
    quiet_s: 1.2523978480409831e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.1829808611241892f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.osc[middle].osc`.
static E11_REFLEXES_OSC_MIDDLE_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(378112) as *const [[F; 2]; 200])
};
/// Bias currents of `reflexes.osc[middle].osc`.
static E11_REFLEXES_OSC_MIDDLE_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(381312) as *const [F; 200])
};
/// Initial voltages of `reflexes.osc[middle].osc`.
static E11_REFLEXES_OSC_MIDDLE_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(382912) as *const [F; 200])
};
const E11_REFLEXES_OSC_MIDDLE_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.326934733471559e-22f64,
    quiet_s: 5.3372304033444074e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8333187616562074f64,
        level: (-1.2397982761829025f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.primitive[middle]`.
static E12_REFLEXES_PRIMITIVE_MIDDLE_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(384512) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.primitive[middle]`.
static E12_REFLEXES_PRIMITIVE_MIDDLE_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(386112) as *const [F; 200])
};
/// Initial voltages of `reflexes.primitive[middle]`.
static E12_REFLEXES_PRIMITIVE_MIDDLE_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(387712) as *const [F; 200])
};
const E12_REFLEXES_PRIMITIVE_MIDDLE_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 6.700005233918766e-23f64,
    quiet_s: 2.0376344870428567e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.31173679087615f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.finger[ring]`.
static E13_REFLEXES_FINGER_RING_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(389312) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.finger[ring]`.
static E13_REFLEXES_FINGER_RING_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(390912) as *const [F; 200])
};
/// Initial voltages of `reflexes.finger[ring]`.
static E13_REFLEXES_FINGER_RING_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(392512) as *const [F; 200])
};
const E13_REFLEXES_FINGER_RING_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.539745500871088e-22f64,
    quiet_s: 3.577465371791823e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.210372778005449f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.osc[ring].osc`.
static E14_REFLEXES_OSC_RING_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(394112) as *const [[F; 2]; 200])
};
/// Bias currents of `reflexes.osc[ring].osc`.
static E14_REFLEXES_OSC_RING_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(397312) as *const [F; 200])
};
/// Initial voltages of `reflexes.osc[ring].osc`.
static E14_REFLEXES_OSC_RING_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(398912) as *const [F; 200])
};
const E14_REFLEXES_OSC_RING_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.4026493868198462e-23f64,
    quiet_s: 7.467087710061289e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.833244055772313f64,
        level: (-1.2361410201923473f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.primitive[ring]`.
static E15_REFLEXES_PRIMITIVE_RING_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(400512) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.primitive[ring]`.
static E15_REFLEXES_PRIMITIVE_RING_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(402112) as *const [F; 200])
};
/// Initial voltages of `reflexes.primitive[ring]`.
static E15_REFLEXES_PRIMITIVE_RING_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(403712) as *const [F; 200])
};
const E15_REFLEXES_PRIMITIVE_RING_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.132374810425782e-24f64,
    quiet_s: 1.991373102707759e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2707674989385878f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.finger[pinky]`.
static E16_REFLEXES_FINGER_PINKY_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(405312) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.finger[pinky]`.
static E16_REFLEXES_FINGER_PINKY_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(406912) as *const [F; 200])
};
/// Initial voltages of `reflexes.finger[pinky]`.
static E16_REFLEXES_FINGER_PINKY_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(408512) as *const [F; 200])
};
const E16_REFLEXES_FINGER_PINKY_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.480913925723757e-23f64,
    quiet_s: 5.737668234283011e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2693657185244605f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.osc[pinky].osc`.
static E17_REFLEXES_OSC_PINKY_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(410112) as *const [[F; 2]; 200])
};
/// Bias currents of `reflexes.osc[pinky].osc`.
static E17_REFLEXES_OSC_PINKY_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(413312) as *const [F; 200])
};
/// Initial voltages of `reflexes.osc[pinky].osc`.
static E17_REFLEXES_OSC_PINKY_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(414912) as *const [F; 200])
};
const E17_REFLEXES_OSC_PINKY_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 3.0938905045878494e-23f64,
    quiet_s: 6.083959148051952e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8333260590623531f64,
        level: (-1.3142463372075714f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.primitive[pinky]`.
static E18_REFLEXES_PRIMITIVE_PINKY_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(416512) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.primitive[pinky]`.
static E18_REFLEXES_PRIMITIVE_PINKY_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(418112) as *const [F; 200])
};
/// Initial voltages of `reflexes.primitive[pinky]`.
static E18_REFLEXES_PRIMITIVE_PINKY_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(419712) as *const [F; 200])
};
const E18_REFLEXES_PRIMITIVE_PINKY_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 3.994813073303883e-23f64,
    quiet_s: 8.251319611677905e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2843128701201387f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// The model's inputs: set them, then call [`Network::step`]; they hold until changed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// `emg` (8 channels); ros_topic = "/myo_raw/emg", ros_field = "data", ros_type = "std_msgs/Int8MultiArray", description = "raw sEMG of the Myo armband's 8 channels (int8), held between its 200 Hz samples"
    pub emg: [F; 8],
    /// `label` (5 channels); description = "training labels (thumb, index, middle, ring, pinky); only the dataset replay drives them"
    pub label: [F; 5],
}
impl Inputs {
    pub const ZERO: Inputs = Inputs {
        emg: [0.0; 8],
        label: [0.0; 5],
    };
}
impl Default for Inputs {
    fn default() -> Self {
        Self::ZERO
    }
}
/// The model's outputs after the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// `command` (7 channels); ros_topic = "/right_hand/joint_trajectory", ros_field = "positions", ros_type = "trajectory_msgs/JointTrajectory"
    pub command: [F; 7],
}
impl Outputs {
    pub const ZERO: Outputs = Outputs { command: [0.0; 7] };
    /// Table rows of `command`, in channel order.
    pub const COMMAND_ROWS: [&'static str; 7] = [
        "Right_Hand_Thumb_Flexion",
        "Right_Hand_Index_Finger_Distal",
        "Right_Hand_Index_Finger_Proximal",
        "Right_Hand_Middle_Finger_Distal",
        "Right_Hand_Middle_Finger_Proximal",
        "Right_Hand_Ring_Finger",
        "Right_Hand_Pinky",
    ];
    pub const COMMAND_RIGHT_HAND_THUMB_FLEXION: usize = 0;
    pub const COMMAND_RIGHT_HAND_INDEX_FINGER_DISTAL: usize = 1;
    pub const COMMAND_RIGHT_HAND_INDEX_FINGER_PROXIMAL: usize = 2;
    pub const COMMAND_RIGHT_HAND_MIDDLE_FINGER_DISTAL: usize = 3;
    pub const COMMAND_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL: usize = 4;
    pub const COMMAND_RIGHT_HAND_RING_FINGER: usize = 5;
    pub const COMMAND_RIGHT_HAND_PINKY: usize = 6;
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
    /// inputs (`weighted`) of lowpass group 0 (344 bytes)
    lp0_u: [F; 43],
    /// states (outputs) of lowpass group 0 (344 bytes)
    lp0_x: [F; 43],
    /// inputs (`weighted`) of lowpass group 1 (240 bytes)
    lp1_u: [F; 30],
    /// states (outputs) of lowpass group 1 (240 bytes)
    lp1_x: [F; 30],
    /// inputs (`weighted`) of lowpass group 2 (40 bytes)
    lp2_u: [F; 5],
    /// states (outputs) of lowpass group 2 (40 bytes)
    lp2_x: [F; 5],
    /// inputs (`weighted`) of lowpass group 3 (40 bytes)
    lp3_u: [F; 5],
    /// states (outputs) of lowpass group 3 (40 bytes)
    lp3_x: [F; 5],
    /// inputs (`weighted`) of lowpass group 4 (56 bytes)
    lp4_u: [F; 7],
    /// states (outputs) of lowpass group 4 (56 bytes)
    lp4_x: [F; 7],
    /// fused weighted sums of classification.emg_in (40 bytes)
    e0_classification_emg_in_acc: [F; 5],
    /// fused weighted sums of classification.cls (80 bytes)
    e1_classification_cls_acc: [F; 10],
    /// fused weighted sums of classification.refined (40 bytes)
    e2_classification_refined_acc: [F; 5],
    /// fused weighted sums of classification.hand (80 bytes)
    e3_classification_hand_acc: [F; 10],
    /// fused weighted sums of reflexes.finger[thumb] (8 bytes)
    e4_reflexes_finger_thumb_acc: [F; 1],
    /// fused weighted sums of reflexes.osc[thumb].osc (40 bytes)
    e5_reflexes_osc_thumb_osc_acc: [F; 5],
    /// fused weighted sums of reflexes.primitive[thumb] (8 bytes)
    e6_reflexes_primitive_thumb_acc: [F; 1],
    /// fused weighted sums of reflexes.finger[index] (8 bytes)
    e7_reflexes_finger_index_acc: [F; 1],
    /// fused weighted sums of reflexes.osc[index].osc (40 bytes)
    e8_reflexes_osc_index_osc_acc: [F; 5],
    /// fused weighted sums of reflexes.primitive[index] (16 bytes)
    e9_reflexes_primitive_index_acc: [F; 2],
    /// fused weighted sums of reflexes.finger[middle] (8 bytes)
    e10_reflexes_finger_middle_acc: [F; 1],
    /// fused weighted sums of reflexes.osc[middle].osc (40 bytes)
    e11_reflexes_osc_middle_osc_acc: [F; 5],
    /// fused weighted sums of reflexes.primitive[middle] (16 bytes)
    e12_reflexes_primitive_middle_acc: [F; 2],
    /// fused weighted sums of reflexes.finger[ring] (8 bytes)
    e13_reflexes_finger_ring_acc: [F; 1],
    /// fused weighted sums of reflexes.osc[ring].osc (40 bytes)
    e14_reflexes_osc_ring_osc_acc: [F; 5],
    /// fused weighted sums of reflexes.primitive[ring] (8 bytes)
    e15_reflexes_primitive_ring_acc: [F; 1],
    /// fused weighted sums of reflexes.finger[pinky] (8 bytes)
    e16_reflexes_finger_pinky_acc: [F; 1],
    /// fused weighted sums of reflexes.osc[pinky].osc (40 bytes)
    e17_reflexes_osc_pinky_osc_acc: [F; 5],
    /// fused weighted sums of reflexes.primitive[pinky] (8 bytes)
    e18_reflexes_primitive_pinky_acc: [F; 1],
    /// input of command (56 bytes)
    n2_command_in: [F; 7],
    /// input of reflexes.osc[thumb].start (8 bytes)
    n4_reflexes_osc_thumb_start_in: [F; 1],
    /// output of reflexes.osc[thumb].start (8 bytes)
    n4_reflexes_osc_thumb_start_out: [F; 1],
    /// input of reflexes.osc[thumb].u (8 bytes)
    n5_reflexes_osc_thumb_u_in: [F; 1],
    /// output of reflexes.osc[thumb].u (8 bytes)
    n5_reflexes_osc_thumb_u_out: [F; 1],
    /// input of reflexes.osc[thumb].kick (8 bytes)
    n8_reflexes_osc_thumb_kick_in: [F; 1],
    /// output of reflexes.osc[thumb].kick (8 bytes)
    n8_reflexes_osc_thumb_kick_out: [F; 1],
    /// input of reflexes.osc[index].start (8 bytes)
    n9_reflexes_osc_index_start_in: [F; 1],
    /// output of reflexes.osc[index].start (8 bytes)
    n9_reflexes_osc_index_start_out: [F; 1],
    /// input of reflexes.osc[index].u (8 bytes)
    n10_reflexes_osc_index_u_in: [F; 1],
    /// output of reflexes.osc[index].u (8 bytes)
    n10_reflexes_osc_index_u_out: [F; 1],
    /// input of reflexes.osc[index].kick (8 bytes)
    n13_reflexes_osc_index_kick_in: [F; 1],
    /// output of reflexes.osc[index].kick (8 bytes)
    n13_reflexes_osc_index_kick_out: [F; 1],
    /// input of reflexes.osc[middle].start (8 bytes)
    n14_reflexes_osc_middle_start_in: [F; 1],
    /// output of reflexes.osc[middle].start (8 bytes)
    n14_reflexes_osc_middle_start_out: [F; 1],
    /// input of reflexes.osc[middle].u (8 bytes)
    n15_reflexes_osc_middle_u_in: [F; 1],
    /// output of reflexes.osc[middle].u (8 bytes)
    n15_reflexes_osc_middle_u_out: [F; 1],
    /// input of reflexes.osc[middle].kick (8 bytes)
    n18_reflexes_osc_middle_kick_in: [F; 1],
    /// output of reflexes.osc[middle].kick (8 bytes)
    n18_reflexes_osc_middle_kick_out: [F; 1],
    /// input of reflexes.osc[ring].start (8 bytes)
    n19_reflexes_osc_ring_start_in: [F; 1],
    /// output of reflexes.osc[ring].start (8 bytes)
    n19_reflexes_osc_ring_start_out: [F; 1],
    /// input of reflexes.osc[ring].u (8 bytes)
    n20_reflexes_osc_ring_u_in: [F; 1],
    /// output of reflexes.osc[ring].u (8 bytes)
    n20_reflexes_osc_ring_u_out: [F; 1],
    /// input of reflexes.osc[ring].kick (8 bytes)
    n23_reflexes_osc_ring_kick_in: [F; 1],
    /// output of reflexes.osc[ring].kick (8 bytes)
    n23_reflexes_osc_ring_kick_out: [F; 1],
    /// input of reflexes.osc[pinky].start (8 bytes)
    n24_reflexes_osc_pinky_start_in: [F; 1],
    /// output of reflexes.osc[pinky].start (8 bytes)
    n24_reflexes_osc_pinky_start_out: [F; 1],
    /// input of reflexes.osc[pinky].u (8 bytes)
    n25_reflexes_osc_pinky_u_in: [F; 1],
    /// output of reflexes.osc[pinky].u (8 bytes)
    n25_reflexes_osc_pinky_u_out: [F; 1],
    /// input of reflexes.osc[pinky].kick (8 bytes)
    n28_reflexes_osc_pinky_kick_in: [F; 1],
    /// output of reflexes.osc[pinky].kick (8 bytes)
    n28_reflexes_osc_pinky_kick_out: [F; 1],
    /// decoded input of classification.emg_in (64 bytes)
    e0_classification_emg_in_in: [F; 8],
    /// voltages of classification.emg_in (6400 bytes)
    e0_classification_emg_in_v: [F; 800],
    /// steps left of the refractory periods of classification.emg_in (800 bytes)
    e0_classification_emg_in_r: [u8; 800],
    /// factors of the steps that end the refractory periods of classification.emg_in (6400 bytes)
    e0_classification_emg_in_p: [F; 800],
    /// neurons of classification.emg_in that spiked this step (3216 bytes)
    e0_classification_emg_in_spk: snnc_runtime::Spikes<800>,
    /// decoded input of classification.cls (40 bytes)
    e1_classification_cls_in: [F; 5],
    /// voltages of classification.cls (4000 bytes)
    e1_classification_cls_v: [F; 500],
    /// steps left of the refractory periods of classification.cls (500 bytes)
    e1_classification_cls_r: [u8; 500],
    /// factors of the steps that end the refractory periods of classification.cls (4000 bytes)
    e1_classification_cls_p: [F; 500],
    /// neurons of classification.cls that spiked this step (2016 bytes)
    e1_classification_cls_spk: snnc_runtime::Spikes<500>,
    /// decoded input of classification.refined (40 bytes)
    e2_classification_refined_in: [F; 5],
    /// voltages of classification.refined (4000 bytes)
    e2_classification_refined_v: [F; 500],
    /// steps left of the refractory periods of classification.refined (500 bytes)
    e2_classification_refined_r: [u8; 500],
    /// factors of the steps that end the refractory periods of classification.refined (4000 bytes)
    e2_classification_refined_p: [F; 500],
    /// neurons of classification.refined that spiked this step (2016 bytes)
    e2_classification_refined_spk: snnc_runtime::Spikes<500>,
    /// decoded input of classification.hand (40 bytes)
    e3_classification_hand_in: [F; 5],
    /// voltages of classification.hand (4000 bytes)
    e3_classification_hand_v: [F; 500],
    /// steps left of the refractory periods of classification.hand (500 bytes)
    e3_classification_hand_r: [u8; 500],
    /// factors of the steps that end the refractory periods of classification.hand (4000 bytes)
    e3_classification_hand_p: [F; 500],
    /// neurons of classification.hand that spiked this step (2016 bytes)
    e3_classification_hand_spk: snnc_runtime::Spikes<500>,
    /// decoded input of reflexes.finger[thumb] (8 bytes)
    e4_reflexes_finger_thumb_in: [F; 1],
    /// voltages of reflexes.finger[thumb] (1600 bytes)
    e4_reflexes_finger_thumb_v: [F; 200],
    /// steps left of the refractory periods of reflexes.finger[thumb] (200 bytes)
    e4_reflexes_finger_thumb_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.finger[thumb] (1600 bytes)
    e4_reflexes_finger_thumb_p: [F; 200],
    /// neurons of reflexes.finger[thumb] that spiked this step (816 bytes)
    e4_reflexes_finger_thumb_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.osc[thumb].osc (16 bytes)
    e5_reflexes_osc_thumb_osc_in: [F; 2],
    /// voltages of reflexes.osc[thumb].osc (1600 bytes)
    e5_reflexes_osc_thumb_osc_v: [F; 200],
    /// steps left of the refractory periods of reflexes.osc[thumb].osc (200 bytes)
    e5_reflexes_osc_thumb_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.osc[thumb].osc (1600 bytes)
    e5_reflexes_osc_thumb_osc_p: [F; 200],
    /// neurons of reflexes.osc[thumb].osc that spiked this step (816 bytes)
    e5_reflexes_osc_thumb_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.primitive[thumb] (8 bytes)
    e6_reflexes_primitive_thumb_in: [F; 1],
    /// voltages of reflexes.primitive[thumb] (1600 bytes)
    e6_reflexes_primitive_thumb_v: [F; 200],
    /// steps left of the refractory periods of reflexes.primitive[thumb] (200 bytes)
    e6_reflexes_primitive_thumb_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.primitive[thumb] (1600 bytes)
    e6_reflexes_primitive_thumb_p: [F; 200],
    /// neurons of reflexes.primitive[thumb] that spiked this step (816 bytes)
    e6_reflexes_primitive_thumb_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.finger[index] (8 bytes)
    e7_reflexes_finger_index_in: [F; 1],
    /// voltages of reflexes.finger[index] (1600 bytes)
    e7_reflexes_finger_index_v: [F; 200],
    /// steps left of the refractory periods of reflexes.finger[index] (200 bytes)
    e7_reflexes_finger_index_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.finger[index] (1600 bytes)
    e7_reflexes_finger_index_p: [F; 200],
    /// neurons of reflexes.finger[index] that spiked this step (816 bytes)
    e7_reflexes_finger_index_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.osc[index].osc (16 bytes)
    e8_reflexes_osc_index_osc_in: [F; 2],
    /// voltages of reflexes.osc[index].osc (1600 bytes)
    e8_reflexes_osc_index_osc_v: [F; 200],
    /// steps left of the refractory periods of reflexes.osc[index].osc (200 bytes)
    e8_reflexes_osc_index_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.osc[index].osc (1600 bytes)
    e8_reflexes_osc_index_osc_p: [F; 200],
    /// neurons of reflexes.osc[index].osc that spiked this step (816 bytes)
    e8_reflexes_osc_index_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.primitive[index] (8 bytes)
    e9_reflexes_primitive_index_in: [F; 1],
    /// voltages of reflexes.primitive[index] (1600 bytes)
    e9_reflexes_primitive_index_v: [F; 200],
    /// steps left of the refractory periods of reflexes.primitive[index] (200 bytes)
    e9_reflexes_primitive_index_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.primitive[index] (1600 bytes)
    e9_reflexes_primitive_index_p: [F; 200],
    /// neurons of reflexes.primitive[index] that spiked this step (816 bytes)
    e9_reflexes_primitive_index_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.finger[middle] (8 bytes)
    e10_reflexes_finger_middle_in: [F; 1],
    /// voltages of reflexes.finger[middle] (1600 bytes)
    e10_reflexes_finger_middle_v: [F; 200],
    /// steps left of the refractory periods of reflexes.finger[middle] (200 bytes)
    e10_reflexes_finger_middle_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.finger[middle] (1600 bytes)
    e10_reflexes_finger_middle_p: [F; 200],
    /// neurons of reflexes.finger[middle] that spiked this step (816 bytes)
    e10_reflexes_finger_middle_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.osc[middle].osc (16 bytes)
    e11_reflexes_osc_middle_osc_in: [F; 2],
    /// voltages of reflexes.osc[middle].osc (1600 bytes)
    e11_reflexes_osc_middle_osc_v: [F; 200],
    /// steps left of the refractory periods of reflexes.osc[middle].osc (200 bytes)
    e11_reflexes_osc_middle_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.osc[middle].osc (1600 bytes)
    e11_reflexes_osc_middle_osc_p: [F; 200],
    /// neurons of reflexes.osc[middle].osc that spiked this step (816 bytes)
    e11_reflexes_osc_middle_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.primitive[middle] (8 bytes)
    e12_reflexes_primitive_middle_in: [F; 1],
    /// voltages of reflexes.primitive[middle] (1600 bytes)
    e12_reflexes_primitive_middle_v: [F; 200],
    /// steps left of the refractory periods of reflexes.primitive[middle] (200 bytes)
    e12_reflexes_primitive_middle_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.primitive[middle] (1600 bytes)
    e12_reflexes_primitive_middle_p: [F; 200],
    /// neurons of reflexes.primitive[middle] that spiked this step (816 bytes)
    e12_reflexes_primitive_middle_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.finger[ring] (8 bytes)
    e13_reflexes_finger_ring_in: [F; 1],
    /// voltages of reflexes.finger[ring] (1600 bytes)
    e13_reflexes_finger_ring_v: [F; 200],
    /// steps left of the refractory periods of reflexes.finger[ring] (200 bytes)
    e13_reflexes_finger_ring_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.finger[ring] (1600 bytes)
    e13_reflexes_finger_ring_p: [F; 200],
    /// neurons of reflexes.finger[ring] that spiked this step (816 bytes)
    e13_reflexes_finger_ring_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.osc[ring].osc (16 bytes)
    e14_reflexes_osc_ring_osc_in: [F; 2],
    /// voltages of reflexes.osc[ring].osc (1600 bytes)
    e14_reflexes_osc_ring_osc_v: [F; 200],
    /// steps left of the refractory periods of reflexes.osc[ring].osc (200 bytes)
    e14_reflexes_osc_ring_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.osc[ring].osc (1600 bytes)
    e14_reflexes_osc_ring_osc_p: [F; 200],
    /// neurons of reflexes.osc[ring].osc that spiked this step (816 bytes)
    e14_reflexes_osc_ring_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.primitive[ring] (8 bytes)
    e15_reflexes_primitive_ring_in: [F; 1],
    /// voltages of reflexes.primitive[ring] (1600 bytes)
    e15_reflexes_primitive_ring_v: [F; 200],
    /// steps left of the refractory periods of reflexes.primitive[ring] (200 bytes)
    e15_reflexes_primitive_ring_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.primitive[ring] (1600 bytes)
    e15_reflexes_primitive_ring_p: [F; 200],
    /// neurons of reflexes.primitive[ring] that spiked this step (816 bytes)
    e15_reflexes_primitive_ring_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.finger[pinky] (8 bytes)
    e16_reflexes_finger_pinky_in: [F; 1],
    /// voltages of reflexes.finger[pinky] (1600 bytes)
    e16_reflexes_finger_pinky_v: [F; 200],
    /// steps left of the refractory periods of reflexes.finger[pinky] (200 bytes)
    e16_reflexes_finger_pinky_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.finger[pinky] (1600 bytes)
    e16_reflexes_finger_pinky_p: [F; 200],
    /// neurons of reflexes.finger[pinky] that spiked this step (816 bytes)
    e16_reflexes_finger_pinky_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.osc[pinky].osc (16 bytes)
    e17_reflexes_osc_pinky_osc_in: [F; 2],
    /// voltages of reflexes.osc[pinky].osc (1600 bytes)
    e17_reflexes_osc_pinky_osc_v: [F; 200],
    /// steps left of the refractory periods of reflexes.osc[pinky].osc (200 bytes)
    e17_reflexes_osc_pinky_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.osc[pinky].osc (1600 bytes)
    e17_reflexes_osc_pinky_osc_p: [F; 200],
    /// neurons of reflexes.osc[pinky].osc that spiked this step (816 bytes)
    e17_reflexes_osc_pinky_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.primitive[pinky] (8 bytes)
    e18_reflexes_primitive_pinky_in: [F; 1],
    /// voltages of reflexes.primitive[pinky] (1600 bytes)
    e18_reflexes_primitive_pinky_v: [F; 200],
    /// steps left of the refractory periods of reflexes.primitive[pinky] (200 bytes)
    e18_reflexes_primitive_pinky_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.primitive[pinky] (1600 bytes)
    e18_reflexes_primitive_pinky_p: [F; 200],
    /// neurons of reflexes.primitive[pinky] that spiked this step (816 bytes)
    e18_reflexes_primitive_pinky_spk: snnc_runtime::Spikes<200>,
    /// value of probe `classification.cls` this step (40 bytes)
    probe0_classification_cls: [F; 5],
    /// value of probe `hand_activation` this step (40 bytes)
    probe1_hand_activation: [F; 5],
    /// value of probe `commands` this step (56 bytes)
    probe2_commands: [F; 7],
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
            lp0_u: [0.0; 43],
            lp0_x: [0.0; 43],
            lp1_u: [0.0; 30],
            lp1_x: [0.0; 30],
            lp2_u: [0.0; 5],
            lp2_x: [0.0; 5],
            lp3_u: [0.0; 5],
            lp3_x: [0.0; 5],
            lp4_u: [0.0; 7],
            lp4_x: [0.0; 7],
            e0_classification_emg_in_acc: [0.0; 5],
            e1_classification_cls_acc: [0.0; 10],
            e2_classification_refined_acc: [0.0; 5],
            e3_classification_hand_acc: [0.0; 10],
            e4_reflexes_finger_thumb_acc: [0.0; 1],
            e5_reflexes_osc_thumb_osc_acc: [0.0; 5],
            e6_reflexes_primitive_thumb_acc: [0.0; 1],
            e7_reflexes_finger_index_acc: [0.0; 1],
            e8_reflexes_osc_index_osc_acc: [0.0; 5],
            e9_reflexes_primitive_index_acc: [0.0; 2],
            e10_reflexes_finger_middle_acc: [0.0; 1],
            e11_reflexes_osc_middle_osc_acc: [0.0; 5],
            e12_reflexes_primitive_middle_acc: [0.0; 2],
            e13_reflexes_finger_ring_acc: [0.0; 1],
            e14_reflexes_osc_ring_osc_acc: [0.0; 5],
            e15_reflexes_primitive_ring_acc: [0.0; 1],
            e16_reflexes_finger_pinky_acc: [0.0; 1],
            e17_reflexes_osc_pinky_osc_acc: [0.0; 5],
            e18_reflexes_primitive_pinky_acc: [0.0; 1],
            n2_command_in: [0.0; 7],
            n4_reflexes_osc_thumb_start_in: [0.0; 1],
            n4_reflexes_osc_thumb_start_out: [0.0; 1],
            n5_reflexes_osc_thumb_u_in: [0.0; 1],
            n5_reflexes_osc_thumb_u_out: [0.0; 1],
            n8_reflexes_osc_thumb_kick_in: [0.0; 1],
            n8_reflexes_osc_thumb_kick_out: [0.0; 1],
            n9_reflexes_osc_index_start_in: [0.0; 1],
            n9_reflexes_osc_index_start_out: [0.0; 1],
            n10_reflexes_osc_index_u_in: [0.0; 1],
            n10_reflexes_osc_index_u_out: [0.0; 1],
            n13_reflexes_osc_index_kick_in: [0.0; 1],
            n13_reflexes_osc_index_kick_out: [0.0; 1],
            n14_reflexes_osc_middle_start_in: [0.0; 1],
            n14_reflexes_osc_middle_start_out: [0.0; 1],
            n15_reflexes_osc_middle_u_in: [0.0; 1],
            n15_reflexes_osc_middle_u_out: [0.0; 1],
            n18_reflexes_osc_middle_kick_in: [0.0; 1],
            n18_reflexes_osc_middle_kick_out: [0.0; 1],
            n19_reflexes_osc_ring_start_in: [0.0; 1],
            n19_reflexes_osc_ring_start_out: [0.0; 1],
            n20_reflexes_osc_ring_u_in: [0.0; 1],
            n20_reflexes_osc_ring_u_out: [0.0; 1],
            n23_reflexes_osc_ring_kick_in: [0.0; 1],
            n23_reflexes_osc_ring_kick_out: [0.0; 1],
            n24_reflexes_osc_pinky_start_in: [0.0; 1],
            n24_reflexes_osc_pinky_start_out: [0.0; 1],
            n25_reflexes_osc_pinky_u_in: [0.0; 1],
            n25_reflexes_osc_pinky_u_out: [0.0; 1],
            n28_reflexes_osc_pinky_kick_in: [0.0; 1],
            n28_reflexes_osc_pinky_kick_out: [0.0; 1],
            e0_classification_emg_in_in: [0.0; 8],
            e0_classification_emg_in_v: *E0_CLASSIFICATION_EMG_IN_V0,
            e0_classification_emg_in_r: [0; 800],
            e0_classification_emg_in_p: [0.0; 800],
            e0_classification_emg_in_spk: snnc_runtime::Spikes::new(),
            e1_classification_cls_in: [0.0; 5],
            e1_classification_cls_v: *E1_CLASSIFICATION_CLS_V0,
            e1_classification_cls_r: [0; 500],
            e1_classification_cls_p: [0.0; 500],
            e1_classification_cls_spk: snnc_runtime::Spikes::new(),
            e2_classification_refined_in: [0.0; 5],
            e2_classification_refined_v: *E2_CLASSIFICATION_REFINED_V0,
            e2_classification_refined_r: [0; 500],
            e2_classification_refined_p: [0.0; 500],
            e2_classification_refined_spk: snnc_runtime::Spikes::new(),
            e3_classification_hand_in: [0.0; 5],
            e3_classification_hand_v: *E3_CLASSIFICATION_HAND_V0,
            e3_classification_hand_r: [0; 500],
            e3_classification_hand_p: [0.0; 500],
            e3_classification_hand_spk: snnc_runtime::Spikes::new(),
            e4_reflexes_finger_thumb_in: [0.0; 1],
            e4_reflexes_finger_thumb_v: *E4_REFLEXES_FINGER_THUMB_V0,
            e4_reflexes_finger_thumb_r: [0; 200],
            e4_reflexes_finger_thumb_p: [0.0; 200],
            e4_reflexes_finger_thumb_spk: snnc_runtime::Spikes::new(),
            e5_reflexes_osc_thumb_osc_in: [0.0; 2],
            e5_reflexes_osc_thumb_osc_v: *E5_REFLEXES_OSC_THUMB_OSC_V0,
            e5_reflexes_osc_thumb_osc_r: [0; 200],
            e5_reflexes_osc_thumb_osc_p: [0.0; 200],
            e5_reflexes_osc_thumb_osc_spk: snnc_runtime::Spikes::new(),
            e6_reflexes_primitive_thumb_in: [0.0; 1],
            e6_reflexes_primitive_thumb_v: *E6_REFLEXES_PRIMITIVE_THUMB_V0,
            e6_reflexes_primitive_thumb_r: [0; 200],
            e6_reflexes_primitive_thumb_p: [0.0; 200],
            e6_reflexes_primitive_thumb_spk: snnc_runtime::Spikes::new(),
            e7_reflexes_finger_index_in: [0.0; 1],
            e7_reflexes_finger_index_v: *E7_REFLEXES_FINGER_INDEX_V0,
            e7_reflexes_finger_index_r: [0; 200],
            e7_reflexes_finger_index_p: [0.0; 200],
            e7_reflexes_finger_index_spk: snnc_runtime::Spikes::new(),
            e8_reflexes_osc_index_osc_in: [0.0; 2],
            e8_reflexes_osc_index_osc_v: *E8_REFLEXES_OSC_INDEX_OSC_V0,
            e8_reflexes_osc_index_osc_r: [0; 200],
            e8_reflexes_osc_index_osc_p: [0.0; 200],
            e8_reflexes_osc_index_osc_spk: snnc_runtime::Spikes::new(),
            e9_reflexes_primitive_index_in: [0.0; 1],
            e9_reflexes_primitive_index_v: *E9_REFLEXES_PRIMITIVE_INDEX_V0,
            e9_reflexes_primitive_index_r: [0; 200],
            e9_reflexes_primitive_index_p: [0.0; 200],
            e9_reflexes_primitive_index_spk: snnc_runtime::Spikes::new(),
            e10_reflexes_finger_middle_in: [0.0; 1],
            e10_reflexes_finger_middle_v: *E10_REFLEXES_FINGER_MIDDLE_V0,
            e10_reflexes_finger_middle_r: [0; 200],
            e10_reflexes_finger_middle_p: [0.0; 200],
            e10_reflexes_finger_middle_spk: snnc_runtime::Spikes::new(),
            e11_reflexes_osc_middle_osc_in: [0.0; 2],
            e11_reflexes_osc_middle_osc_v: *E11_REFLEXES_OSC_MIDDLE_OSC_V0,
            e11_reflexes_osc_middle_osc_r: [0; 200],
            e11_reflexes_osc_middle_osc_p: [0.0; 200],
            e11_reflexes_osc_middle_osc_spk: snnc_runtime::Spikes::new(),
            e12_reflexes_primitive_middle_in: [0.0; 1],
            e12_reflexes_primitive_middle_v: *E12_REFLEXES_PRIMITIVE_MIDDLE_V0,
            e12_reflexes_primitive_middle_r: [0; 200],
            e12_reflexes_primitive_middle_p: [0.0; 200],
            e12_reflexes_primitive_middle_spk: snnc_runtime::Spikes::new(),
            e13_reflexes_finger_ring_in: [0.0; 1],
            e13_reflexes_finger_ring_v: *E13_REFLEXES_FINGER_RING_V0,
            e13_reflexes_finger_ring_r: [0; 200],
            e13_reflexes_finger_ring_p: [0.0; 200],
            e13_reflexes_finger_ring_spk: snnc_runtime::Spikes::new(),
            e14_reflexes_osc_ring_osc_in: [0.0; 2],
            e14_reflexes_osc_ring_osc_v: *E14_REFLEXES_OSC_RING_OSC_V0,
            e14_reflexes_osc_ring_osc_r: [0; 200],
            e14_reflexes_osc_ring_osc_p: [0.0; 200],
            e14_reflexes_osc_ring_osc_spk: snnc_runtime::Spikes::new(),
            e15_reflexes_primitive_ring_in: [0.0; 1],
            e15_reflexes_primitive_ring_v: *E15_REFLEXES_PRIMITIVE_RING_V0,
            e15_reflexes_primitive_ring_r: [0; 200],
            e15_reflexes_primitive_ring_p: [0.0; 200],
            e15_reflexes_primitive_ring_spk: snnc_runtime::Spikes::new(),
            e16_reflexes_finger_pinky_in: [0.0; 1],
            e16_reflexes_finger_pinky_v: *E16_REFLEXES_FINGER_PINKY_V0,
            e16_reflexes_finger_pinky_r: [0; 200],
            e16_reflexes_finger_pinky_p: [0.0; 200],
            e16_reflexes_finger_pinky_spk: snnc_runtime::Spikes::new(),
            e17_reflexes_osc_pinky_osc_in: [0.0; 2],
            e17_reflexes_osc_pinky_osc_v: *E17_REFLEXES_OSC_PINKY_OSC_V0,
            e17_reflexes_osc_pinky_osc_r: [0; 200],
            e17_reflexes_osc_pinky_osc_p: [0.0; 200],
            e17_reflexes_osc_pinky_osc_spk: snnc_runtime::Spikes::new(),
            e18_reflexes_primitive_pinky_in: [0.0; 1],
            e18_reflexes_primitive_pinky_v: *E18_REFLEXES_PRIMITIVE_PINKY_V0,
            e18_reflexes_primitive_pinky_r: [0; 200],
            e18_reflexes_primitive_pinky_p: [0.0; 200],
            e18_reflexes_primitive_pinky_spk: snnc_runtime::Spikes::new(),
            probe0_classification_cls: [0.0; 5],
            probe1_hand_activation: [0.0; 5],
            probe2_commands: [0.0; 7],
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
        self.lp0_u = [0.0; 43];
        self.lp0_x = [0.0; 43];
        self.lp1_u = [0.0; 30];
        self.lp1_x = [0.0; 30];
        self.lp2_u = [0.0; 5];
        self.lp2_x = [0.0; 5];
        self.lp3_u = [0.0; 5];
        self.lp3_x = [0.0; 5];
        self.lp4_u = [0.0; 7];
        self.lp4_x = [0.0; 7];
        self.e0_classification_emg_in_acc = [0.0; 5];
        self.e1_classification_cls_acc = [0.0; 10];
        self.e2_classification_refined_acc = [0.0; 5];
        self.e3_classification_hand_acc = [0.0; 10];
        self.e4_reflexes_finger_thumb_acc = [0.0; 1];
        self.e5_reflexes_osc_thumb_osc_acc = [0.0; 5];
        self.e6_reflexes_primitive_thumb_acc = [0.0; 1];
        self.e7_reflexes_finger_index_acc = [0.0; 1];
        self.e8_reflexes_osc_index_osc_acc = [0.0; 5];
        self.e9_reflexes_primitive_index_acc = [0.0; 2];
        self.e10_reflexes_finger_middle_acc = [0.0; 1];
        self.e11_reflexes_osc_middle_osc_acc = [0.0; 5];
        self.e12_reflexes_primitive_middle_acc = [0.0; 2];
        self.e13_reflexes_finger_ring_acc = [0.0; 1];
        self.e14_reflexes_osc_ring_osc_acc = [0.0; 5];
        self.e15_reflexes_primitive_ring_acc = [0.0; 1];
        self.e16_reflexes_finger_pinky_acc = [0.0; 1];
        self.e17_reflexes_osc_pinky_osc_acc = [0.0; 5];
        self.e18_reflexes_primitive_pinky_acc = [0.0; 1];
        self.n2_command_in = [0.0; 7];
        self.n4_reflexes_osc_thumb_start_in = [0.0; 1];
        self.n4_reflexes_osc_thumb_start_out = [0.0; 1];
        self.n5_reflexes_osc_thumb_u_in = [0.0; 1];
        self.n5_reflexes_osc_thumb_u_out = [0.0; 1];
        self.n8_reflexes_osc_thumb_kick_in = [0.0; 1];
        self.n8_reflexes_osc_thumb_kick_out = [0.0; 1];
        self.n9_reflexes_osc_index_start_in = [0.0; 1];
        self.n9_reflexes_osc_index_start_out = [0.0; 1];
        self.n10_reflexes_osc_index_u_in = [0.0; 1];
        self.n10_reflexes_osc_index_u_out = [0.0; 1];
        self.n13_reflexes_osc_index_kick_in = [0.0; 1];
        self.n13_reflexes_osc_index_kick_out = [0.0; 1];
        self.n14_reflexes_osc_middle_start_in = [0.0; 1];
        self.n14_reflexes_osc_middle_start_out = [0.0; 1];
        self.n15_reflexes_osc_middle_u_in = [0.0; 1];
        self.n15_reflexes_osc_middle_u_out = [0.0; 1];
        self.n18_reflexes_osc_middle_kick_in = [0.0; 1];
        self.n18_reflexes_osc_middle_kick_out = [0.0; 1];
        self.n19_reflexes_osc_ring_start_in = [0.0; 1];
        self.n19_reflexes_osc_ring_start_out = [0.0; 1];
        self.n20_reflexes_osc_ring_u_in = [0.0; 1];
        self.n20_reflexes_osc_ring_u_out = [0.0; 1];
        self.n23_reflexes_osc_ring_kick_in = [0.0; 1];
        self.n23_reflexes_osc_ring_kick_out = [0.0; 1];
        self.n24_reflexes_osc_pinky_start_in = [0.0; 1];
        self.n24_reflexes_osc_pinky_start_out = [0.0; 1];
        self.n25_reflexes_osc_pinky_u_in = [0.0; 1];
        self.n25_reflexes_osc_pinky_u_out = [0.0; 1];
        self.n28_reflexes_osc_pinky_kick_in = [0.0; 1];
        self.n28_reflexes_osc_pinky_kick_out = [0.0; 1];
        self.e0_classification_emg_in_in = [0.0; 8];
        self.e0_classification_emg_in_v = *E0_CLASSIFICATION_EMG_IN_V0;
        self.e0_classification_emg_in_r = [0; 800];
        self.e0_classification_emg_in_p = [0.0; 800];
        self.e0_classification_emg_in_spk = snnc_runtime::Spikes::new();
        self.e1_classification_cls_in = [0.0; 5];
        self.e1_classification_cls_v = *E1_CLASSIFICATION_CLS_V0;
        self.e1_classification_cls_r = [0; 500];
        self.e1_classification_cls_p = [0.0; 500];
        self.e1_classification_cls_spk = snnc_runtime::Spikes::new();
        self.e2_classification_refined_in = [0.0; 5];
        self.e2_classification_refined_v = *E2_CLASSIFICATION_REFINED_V0;
        self.e2_classification_refined_r = [0; 500];
        self.e2_classification_refined_p = [0.0; 500];
        self.e2_classification_refined_spk = snnc_runtime::Spikes::new();
        self.e3_classification_hand_in = [0.0; 5];
        self.e3_classification_hand_v = *E3_CLASSIFICATION_HAND_V0;
        self.e3_classification_hand_r = [0; 500];
        self.e3_classification_hand_p = [0.0; 500];
        self.e3_classification_hand_spk = snnc_runtime::Spikes::new();
        self.e4_reflexes_finger_thumb_in = [0.0; 1];
        self.e4_reflexes_finger_thumb_v = *E4_REFLEXES_FINGER_THUMB_V0;
        self.e4_reflexes_finger_thumb_r = [0; 200];
        self.e4_reflexes_finger_thumb_p = [0.0; 200];
        self.e4_reflexes_finger_thumb_spk = snnc_runtime::Spikes::new();
        self.e5_reflexes_osc_thumb_osc_in = [0.0; 2];
        self.e5_reflexes_osc_thumb_osc_v = *E5_REFLEXES_OSC_THUMB_OSC_V0;
        self.e5_reflexes_osc_thumb_osc_r = [0; 200];
        self.e5_reflexes_osc_thumb_osc_p = [0.0; 200];
        self.e5_reflexes_osc_thumb_osc_spk = snnc_runtime::Spikes::new();
        self.e6_reflexes_primitive_thumb_in = [0.0; 1];
        self.e6_reflexes_primitive_thumb_v = *E6_REFLEXES_PRIMITIVE_THUMB_V0;
        self.e6_reflexes_primitive_thumb_r = [0; 200];
        self.e6_reflexes_primitive_thumb_p = [0.0; 200];
        self.e6_reflexes_primitive_thumb_spk = snnc_runtime::Spikes::new();
        self.e7_reflexes_finger_index_in = [0.0; 1];
        self.e7_reflexes_finger_index_v = *E7_REFLEXES_FINGER_INDEX_V0;
        self.e7_reflexes_finger_index_r = [0; 200];
        self.e7_reflexes_finger_index_p = [0.0; 200];
        self.e7_reflexes_finger_index_spk = snnc_runtime::Spikes::new();
        self.e8_reflexes_osc_index_osc_in = [0.0; 2];
        self.e8_reflexes_osc_index_osc_v = *E8_REFLEXES_OSC_INDEX_OSC_V0;
        self.e8_reflexes_osc_index_osc_r = [0; 200];
        self.e8_reflexes_osc_index_osc_p = [0.0; 200];
        self.e8_reflexes_osc_index_osc_spk = snnc_runtime::Spikes::new();
        self.e9_reflexes_primitive_index_in = [0.0; 1];
        self.e9_reflexes_primitive_index_v = *E9_REFLEXES_PRIMITIVE_INDEX_V0;
        self.e9_reflexes_primitive_index_r = [0; 200];
        self.e9_reflexes_primitive_index_p = [0.0; 200];
        self.e9_reflexes_primitive_index_spk = snnc_runtime::Spikes::new();
        self.e10_reflexes_finger_middle_in = [0.0; 1];
        self.e10_reflexes_finger_middle_v = *E10_REFLEXES_FINGER_MIDDLE_V0;
        self.e10_reflexes_finger_middle_r = [0; 200];
        self.e10_reflexes_finger_middle_p = [0.0; 200];
        self.e10_reflexes_finger_middle_spk = snnc_runtime::Spikes::new();
        self.e11_reflexes_osc_middle_osc_in = [0.0; 2];
        self.e11_reflexes_osc_middle_osc_v = *E11_REFLEXES_OSC_MIDDLE_OSC_V0;
        self.e11_reflexes_osc_middle_osc_r = [0; 200];
        self.e11_reflexes_osc_middle_osc_p = [0.0; 200];
        self.e11_reflexes_osc_middle_osc_spk = snnc_runtime::Spikes::new();
        self.e12_reflexes_primitive_middle_in = [0.0; 1];
        self.e12_reflexes_primitive_middle_v = *E12_REFLEXES_PRIMITIVE_MIDDLE_V0;
        self.e12_reflexes_primitive_middle_r = [0; 200];
        self.e12_reflexes_primitive_middle_p = [0.0; 200];
        self.e12_reflexes_primitive_middle_spk = snnc_runtime::Spikes::new();
        self.e13_reflexes_finger_ring_in = [0.0; 1];
        self.e13_reflexes_finger_ring_v = *E13_REFLEXES_FINGER_RING_V0;
        self.e13_reflexes_finger_ring_r = [0; 200];
        self.e13_reflexes_finger_ring_p = [0.0; 200];
        self.e13_reflexes_finger_ring_spk = snnc_runtime::Spikes::new();
        self.e14_reflexes_osc_ring_osc_in = [0.0; 2];
        self.e14_reflexes_osc_ring_osc_v = *E14_REFLEXES_OSC_RING_OSC_V0;
        self.e14_reflexes_osc_ring_osc_r = [0; 200];
        self.e14_reflexes_osc_ring_osc_p = [0.0; 200];
        self.e14_reflexes_osc_ring_osc_spk = snnc_runtime::Spikes::new();
        self.e15_reflexes_primitive_ring_in = [0.0; 1];
        self.e15_reflexes_primitive_ring_v = *E15_REFLEXES_PRIMITIVE_RING_V0;
        self.e15_reflexes_primitive_ring_r = [0; 200];
        self.e15_reflexes_primitive_ring_p = [0.0; 200];
        self.e15_reflexes_primitive_ring_spk = snnc_runtime::Spikes::new();
        self.e16_reflexes_finger_pinky_in = [0.0; 1];
        self.e16_reflexes_finger_pinky_v = *E16_REFLEXES_FINGER_PINKY_V0;
        self.e16_reflexes_finger_pinky_r = [0; 200];
        self.e16_reflexes_finger_pinky_p = [0.0; 200];
        self.e16_reflexes_finger_pinky_spk = snnc_runtime::Spikes::new();
        self.e17_reflexes_osc_pinky_osc_in = [0.0; 2];
        self.e17_reflexes_osc_pinky_osc_v = *E17_REFLEXES_OSC_PINKY_OSC_V0;
        self.e17_reflexes_osc_pinky_osc_r = [0; 200];
        self.e17_reflexes_osc_pinky_osc_p = [0.0; 200];
        self.e17_reflexes_osc_pinky_osc_spk = snnc_runtime::Spikes::new();
        self.e18_reflexes_primitive_pinky_in = [0.0; 1];
        self.e18_reflexes_primitive_pinky_v = *E18_REFLEXES_PRIMITIVE_PINKY_V0;
        self.e18_reflexes_primitive_pinky_r = [0; 200];
        self.e18_reflexes_primitive_pinky_p = [0.0; 200];
        self.e18_reflexes_primitive_pinky_spk = snnc_runtime::Spikes::new();
        self.probe0_classification_cls = [0.0; 5];
        self.probe1_hand_activation = [0.0; 5];
        self.probe2_commands = [0.0; 7];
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
                    .chain(self.probe0_classification_cls.iter())
                    .chain(self.probe1_hand_activation.iter())
                    .chain(self.probe2_commands.iter()),
            )
        {
            *o = snnc_runtime::Real::to_f64(*v);
        }
    }
    /// Probe `classification.cls` (Value of `classification.cls`) this step.
    pub fn probe_classification_cls(&self) -> &[F; 5] {
        &self.probe0_classification_cls
    }
    /// Probe `hand_activation` (Value of `classification.hand`) this step.
    pub fn probe_hand_activation(&self) -> &[F; 5] {
        &self.probe1_hand_activation
    }
    /// Probe `commands` (Value of `command`) this step.
    pub fn probe_commands(&self) -> &[F; 7] {
        &self.probe2_commands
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
                net.lp0_u[r] = acc[r];
            }
        }
    }
    // command (node)
    {
        net.n2_command_in = [0.0; 7];
        net.n2_command_in[0] += net.lp4_x[0];
        net.n2_command_in[1] += net.lp4_x[1];
        net.n2_command_in[2] += net.lp4_x[2];
        net.n2_command_in[3] += net.lp4_x[3];
        net.n2_command_in[4] += net.lp4_x[4];
        net.n2_command_in[5] += net.lp4_x[5];
        net.n2_command_in[6] += net.lp4_x[6];
        net.outputs.command = net.n2_command_in;
    }
    // reflexes.osc[thumb].start (node)
    {
        net.n4_reflexes_osc_thumb_start_in = [0.0; 1];
        for r in 0..1 {
            net.n4_reflexes_osc_thumb_start_in[r] += net.lp0_x[25 + r];
        }
        net.n4_reflexes_osc_thumb_start_out = net.n4_reflexes_osc_thumb_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n4_reflexes_osc_thumb_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C10_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n4_reflexes_osc_thumb_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C11_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[r] = acc[r];
            }
        }
    }
    // reflexes.osc[thumb].u (node)
    {
        net.n5_reflexes_osc_thumb_u_in = [0.0; 1];
        for r in 0..1 {
            net.n5_reflexes_osc_thumb_u_in[r] += net.lp0_x[24 + r];
        }
        net.n5_reflexes_osc_thumb_u_out = net.n5_reflexes_osc_thumb_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n5_reflexes_osc_thumb_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C17_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[26 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[thumb].kick (node)
    {
        net.n8_reflexes_osc_thumb_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n8_reflexes_osc_thumb_kick_in[r] += net.lp2_x[r];
        }
        for r in 0..1 {
            net.n8_reflexes_osc_thumb_kick_in[r] += net.lp3_x[r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n8_reflexes_osc_thumb_kick_in[i],
        ));
        net.n8_reflexes_osc_thumb_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n8_reflexes_osc_thumb_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C12_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp1_u[4 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[index].start (node)
    {
        net.n9_reflexes_osc_index_start_in = [0.0; 1];
        for r in 0..1 {
            net.n9_reflexes_osc_index_start_in[r] += net.lp0_x[29 + r];
        }
        net.n9_reflexes_osc_index_start_out = net.n9_reflexes_osc_index_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n9_reflexes_osc_index_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C21_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[1 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n9_reflexes_osc_index_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C22_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[1 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[index].u (node)
    {
        net.n10_reflexes_osc_index_u_in = [0.0; 1];
        for r in 0..1 {
            net.n10_reflexes_osc_index_u_in[r] += net.lp0_x[28 + r];
        }
        net.n10_reflexes_osc_index_u_out = net.n10_reflexes_osc_index_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n10_reflexes_osc_index_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C28_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[30 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[index].kick (node)
    {
        net.n13_reflexes_osc_index_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n13_reflexes_osc_index_kick_in[r] += net.lp2_x[1 + r];
        }
        for r in 0..1 {
            net.n13_reflexes_osc_index_kick_in[r] += net.lp3_x[1 + r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n13_reflexes_osc_index_kick_in[i],
        ));
        net.n13_reflexes_osc_index_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n13_reflexes_osc_index_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C23_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp1_u[10 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[middle].start (node)
    {
        net.n14_reflexes_osc_middle_start_in = [0.0; 1];
        for r in 0..1 {
            net.n14_reflexes_osc_middle_start_in[r] += net.lp0_x[33 + r];
        }
        net.n14_reflexes_osc_middle_start_out = net.n14_reflexes_osc_middle_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n14_reflexes_osc_middle_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C32_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[2 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n14_reflexes_osc_middle_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C33_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[2 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[middle].u (node)
    {
        net.n15_reflexes_osc_middle_u_in = [0.0; 1];
        for r in 0..1 {
            net.n15_reflexes_osc_middle_u_in[r] += net.lp0_x[32 + r];
        }
        net.n15_reflexes_osc_middle_u_out = net.n15_reflexes_osc_middle_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n15_reflexes_osc_middle_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C39_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[34 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[middle].kick (node)
    {
        net.n18_reflexes_osc_middle_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n18_reflexes_osc_middle_kick_in[r] += net.lp2_x[2 + r];
        }
        for r in 0..1 {
            net.n18_reflexes_osc_middle_kick_in[r] += net.lp3_x[2 + r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n18_reflexes_osc_middle_kick_in[i],
        ));
        net.n18_reflexes_osc_middle_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n18_reflexes_osc_middle_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C34_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp1_u[16 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[ring].start (node)
    {
        net.n19_reflexes_osc_ring_start_in = [0.0; 1];
        for r in 0..1 {
            net.n19_reflexes_osc_ring_start_in[r] += net.lp0_x[37 + r];
        }
        net.n19_reflexes_osc_ring_start_out = net.n19_reflexes_osc_ring_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n19_reflexes_osc_ring_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C43_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[3 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n19_reflexes_osc_ring_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C44_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[3 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[ring].u (node)
    {
        net.n20_reflexes_osc_ring_u_in = [0.0; 1];
        for r in 0..1 {
            net.n20_reflexes_osc_ring_u_in[r] += net.lp0_x[36 + r];
        }
        net.n20_reflexes_osc_ring_u_out = net.n20_reflexes_osc_ring_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n20_reflexes_osc_ring_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C50_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[38 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[ring].kick (node)
    {
        net.n23_reflexes_osc_ring_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n23_reflexes_osc_ring_kick_in[r] += net.lp2_x[3 + r];
        }
        for r in 0..1 {
            net.n23_reflexes_osc_ring_kick_in[r] += net.lp3_x[3 + r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n23_reflexes_osc_ring_kick_in[i],
        ));
        net.n23_reflexes_osc_ring_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n23_reflexes_osc_ring_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C45_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp1_u[22 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[pinky].start (node)
    {
        net.n24_reflexes_osc_pinky_start_in = [0.0; 1];
        for r in 0..1 {
            net.n24_reflexes_osc_pinky_start_in[r] += net.lp0_x[41 + r];
        }
        net.n24_reflexes_osc_pinky_start_out = net.n24_reflexes_osc_pinky_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n24_reflexes_osc_pinky_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C54_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[4 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n24_reflexes_osc_pinky_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C55_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[4 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[pinky].u (node)
    {
        net.n25_reflexes_osc_pinky_u_in = [0.0; 1];
        for r in 0..1 {
            net.n25_reflexes_osc_pinky_u_in[r] += net.lp0_x[40 + r];
        }
        net.n25_reflexes_osc_pinky_u_out = net.n25_reflexes_osc_pinky_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n25_reflexes_osc_pinky_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C61_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[42 + r] = acc[r];
            }
        }
    }
    // reflexes.osc[pinky].kick (node)
    {
        net.n28_reflexes_osc_pinky_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n28_reflexes_osc_pinky_kick_in[r] += net.lp2_x[4 + r];
        }
        for r in 0..1 {
            net.n28_reflexes_osc_pinky_kick_in[r] += net.lp3_x[4 + r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n28_reflexes_osc_pinky_kick_in[i],
        ));
        net.n28_reflexes_osc_pinky_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n28_reflexes_osc_pinky_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C56_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp1_u[28 + r] = acc[r];
            }
        }
    }
    // classification.emg_in (ensemble, 800 neurons)
    {
        net.e0_classification_emg_in_in = [0.0; 8];
        for r in 0..8 {
            net.e0_classification_emg_in_in[r] += net.lp0_x[r];
        }
        unsafe {
            lif_step_encoded(
                &E0_CLASSIFICATION_EMG_IN_LIF,
                E0_CLASSIFICATION_EMG_IN_ENC,
                E0_CLASSIFICATION_EMG_IN_BIAS,
                &net.e0_classification_emg_in_in,
                &[],
                &[],
                &mut net.e0_classification_emg_in_v,
                &mut net.e0_classification_emg_in_r,
                &mut net.e0_classification_emg_in_p,
                &mut [],
                &mut net.e0_classification_emg_in_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E0_CLASSIFICATION_EMG_IN_COLS,
            &net.e0_classification_emg_in_spk,
            &mut net.e0_classification_emg_in_acc,
        );
        for r in 0..5 {
            net.lp0_u[18 + r] = net.e0_classification_emg_in_acc[r];
        }
    }
    // classification.cls (ensemble, 500 neurons)
    {
        net.e1_classification_cls_in = [0.0; 5];
        for r in 0..5 {
            net.e1_classification_cls_in[r] += net.lp0_x[18 + r];
        }
        unsafe {
            lif_step_encoded(
                &E1_CLASSIFICATION_CLS_LIF,
                E1_CLASSIFICATION_CLS_ENC,
                E1_CLASSIFICATION_CLS_BIAS,
                &net.e1_classification_cls_in,
                &[],
                &[],
                &mut net.e1_classification_cls_v,
                &mut net.e1_classification_cls_r,
                &mut net.e1_classification_cls_p,
                &mut [],
                &mut net.e1_classification_cls_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E1_CLASSIFICATION_CLS_COLS,
            &net.e1_classification_cls_spk,
            &mut net.e1_classification_cls_acc,
        );
        for r in 0..5 {
            net.lp0_u[8 + r] = net.e1_classification_cls_acc[r];
        }
    }
    // classification.refined (ensemble, 500 neurons)
    {
        net.e2_classification_refined_in = [0.0; 5];
        for r in 0..5 {
            net.e2_classification_refined_in[r] += net.lp0_x[8 + r];
        }
        unsafe {
            lif_step_encoded(
                &E2_CLASSIFICATION_REFINED_LIF,
                E2_CLASSIFICATION_REFINED_ENC,
                E2_CLASSIFICATION_REFINED_BIAS,
                &net.e2_classification_refined_in,
                &[],
                &[],
                &mut net.e2_classification_refined_v,
                &mut net.e2_classification_refined_r,
                &mut net.e2_classification_refined_p,
                &mut [],
                &mut net.e2_classification_refined_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E2_CLASSIFICATION_REFINED_COLS,
            &net.e2_classification_refined_spk,
            &mut net.e2_classification_refined_acc,
        );
        for r in 0..5 {
            net.lp0_u[13 + r] = net.e2_classification_refined_acc[r];
        }
    }
    // classification.hand (ensemble, 500 neurons)
    {
        net.e3_classification_hand_in = [0.0; 5];
        for r in 0..5 {
            net.e3_classification_hand_in[r] += net.lp0_x[13 + r];
        }
        unsafe {
            lif_step_encoded(
                &E3_CLASSIFICATION_HAND_LIF,
                E3_CLASSIFICATION_HAND_ENC,
                E3_CLASSIFICATION_HAND_BIAS,
                &net.e3_classification_hand_in,
                &[],
                &[],
                &mut net.e3_classification_hand_v,
                &mut net.e3_classification_hand_r,
                &mut net.e3_classification_hand_p,
                &mut [],
                &mut net.e3_classification_hand_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E3_CLASSIFICATION_HAND_COLS,
            &net.e3_classification_hand_spk,
            &mut net.e3_classification_hand_acc,
        );
        for r in 0..1 {
            net.lp0_u[23 + r] = net.e3_classification_hand_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[27 + r] = net.e3_classification_hand_acc[1 + r];
        }
        for r in 0..1 {
            net.lp0_u[31 + r] = net.e3_classification_hand_acc[2 + r];
        }
        for r in 0..1 {
            net.lp0_u[35 + r] = net.e3_classification_hand_acc[3 + r];
        }
        for r in 0..1 {
            net.lp0_u[39 + r] = net.e3_classification_hand_acc[4 + r];
        }
    }
    // reflexes.finger[thumb] (ensemble, 200 neurons)
    {
        net.e4_reflexes_finger_thumb_in = [0.0; 1];
        for r in 0..1 {
            net.e4_reflexes_finger_thumb_in[r] += net.lp0_x[23 + r];
        }
        unsafe {
            lif_step_encoded(
                &E4_REFLEXES_FINGER_THUMB_LIF,
                E4_REFLEXES_FINGER_THUMB_ENC,
                E4_REFLEXES_FINGER_THUMB_BIAS,
                &net.e4_reflexes_finger_thumb_in,
                &[],
                &[],
                &mut net.e4_reflexes_finger_thumb_v,
                &mut net.e4_reflexes_finger_thumb_r,
                &mut net.e4_reflexes_finger_thumb_p,
                &mut [],
                &mut net.e4_reflexes_finger_thumb_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E4_REFLEXES_FINGER_THUMB_COLS,
            &net.e4_reflexes_finger_thumb_spk,
            &mut net.e4_reflexes_finger_thumb_acc,
        );
        for r in 0..1 {
            net.lp0_u[25 + r] = net.e4_reflexes_finger_thumb_acc[r];
        }
    }
    // reflexes.osc[thumb].osc (ensemble, 200 neurons)
    {
        net.e5_reflexes_osc_thumb_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e5_reflexes_osc_thumb_osc_in[r] += net.lp1_x[r];
        }
        for r in 0..2 {
            net.e5_reflexes_osc_thumb_osc_in[r] += net.lp1_x[2 + r];
        }
        for r in 0..2 {
            net.e5_reflexes_osc_thumb_osc_in[r] += net.lp1_x[4 + r];
        }
        unsafe {
            lif_step_encoded(
                &E5_REFLEXES_OSC_THUMB_OSC_LIF,
                E5_REFLEXES_OSC_THUMB_OSC_ENC,
                E5_REFLEXES_OSC_THUMB_OSC_BIAS,
                &net.e5_reflexes_osc_thumb_osc_in,
                &[],
                &[],
                &mut net.e5_reflexes_osc_thumb_osc_v,
                &mut net.e5_reflexes_osc_thumb_osc_r,
                &mut net.e5_reflexes_osc_thumb_osc_p,
                &mut [],
                &mut net.e5_reflexes_osc_thumb_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E5_REFLEXES_OSC_THUMB_OSC_COLS,
            &net.e5_reflexes_osc_thumb_osc_spk,
            &mut net.e5_reflexes_osc_thumb_osc_acc,
        );
        for r in 0..2 {
            net.lp1_u[r] = net.e5_reflexes_osc_thumb_osc_acc[r];
        }
        for r in 0..2 {
            net.lp1_u[2 + r] = net.e5_reflexes_osc_thumb_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp0_u[24 + r] = net.e5_reflexes_osc_thumb_osc_acc[4 + r];
        }
    }
    // reflexes.primitive[thumb] (ensemble, 200 neurons)
    {
        net.e6_reflexes_primitive_thumb_in = [0.0; 1];
        for r in 0..1 {
            net.e6_reflexes_primitive_thumb_in[r] += net.lp0_x[26 + r];
        }
        unsafe {
            lif_step_encoded(
                &E6_REFLEXES_PRIMITIVE_THUMB_LIF,
                E6_REFLEXES_PRIMITIVE_THUMB_ENC,
                E6_REFLEXES_PRIMITIVE_THUMB_BIAS,
                &net.e6_reflexes_primitive_thumb_in,
                &[],
                &[],
                &mut net.e6_reflexes_primitive_thumb_v,
                &mut net.e6_reflexes_primitive_thumb_r,
                &mut net.e6_reflexes_primitive_thumb_p,
                &mut [],
                &mut net.e6_reflexes_primitive_thumb_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E6_REFLEXES_PRIMITIVE_THUMB_COLS,
            &net.e6_reflexes_primitive_thumb_spk,
            &mut net.e6_reflexes_primitive_thumb_acc,
        );
        for r in 0..1 {
            net.lp4_u[r] = net.e6_reflexes_primitive_thumb_acc[r];
        }
    }
    // reflexes.finger[index] (ensemble, 200 neurons)
    {
        net.e7_reflexes_finger_index_in = [0.0; 1];
        for r in 0..1 {
            net.e7_reflexes_finger_index_in[r] += net.lp0_x[27 + r];
        }
        unsafe {
            lif_step_encoded(
                &E7_REFLEXES_FINGER_INDEX_LIF,
                E7_REFLEXES_FINGER_INDEX_ENC,
                E7_REFLEXES_FINGER_INDEX_BIAS,
                &net.e7_reflexes_finger_index_in,
                &[],
                &[],
                &mut net.e7_reflexes_finger_index_v,
                &mut net.e7_reflexes_finger_index_r,
                &mut net.e7_reflexes_finger_index_p,
                &mut [],
                &mut net.e7_reflexes_finger_index_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E7_REFLEXES_FINGER_INDEX_COLS,
            &net.e7_reflexes_finger_index_spk,
            &mut net.e7_reflexes_finger_index_acc,
        );
        for r in 0..1 {
            net.lp0_u[29 + r] = net.e7_reflexes_finger_index_acc[r];
        }
    }
    // reflexes.osc[index].osc (ensemble, 200 neurons)
    {
        net.e8_reflexes_osc_index_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e8_reflexes_osc_index_osc_in[r] += net.lp1_x[6 + r];
        }
        for r in 0..2 {
            net.e8_reflexes_osc_index_osc_in[r] += net.lp1_x[8 + r];
        }
        for r in 0..2 {
            net.e8_reflexes_osc_index_osc_in[r] += net.lp1_x[10 + r];
        }
        unsafe {
            lif_step_encoded(
                &E8_REFLEXES_OSC_INDEX_OSC_LIF,
                E8_REFLEXES_OSC_INDEX_OSC_ENC,
                E8_REFLEXES_OSC_INDEX_OSC_BIAS,
                &net.e8_reflexes_osc_index_osc_in,
                &[],
                &[],
                &mut net.e8_reflexes_osc_index_osc_v,
                &mut net.e8_reflexes_osc_index_osc_r,
                &mut net.e8_reflexes_osc_index_osc_p,
                &mut [],
                &mut net.e8_reflexes_osc_index_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E8_REFLEXES_OSC_INDEX_OSC_COLS,
            &net.e8_reflexes_osc_index_osc_spk,
            &mut net.e8_reflexes_osc_index_osc_acc,
        );
        for r in 0..2 {
            net.lp1_u[6 + r] = net.e8_reflexes_osc_index_osc_acc[r];
        }
        for r in 0..2 {
            net.lp1_u[8 + r] = net.e8_reflexes_osc_index_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp0_u[28 + r] = net.e8_reflexes_osc_index_osc_acc[4 + r];
        }
    }
    // reflexes.primitive[index] (ensemble, 200 neurons)
    {
        net.e9_reflexes_primitive_index_in = [0.0; 1];
        for r in 0..1 {
            net.e9_reflexes_primitive_index_in[r] += net.lp0_x[30 + r];
        }
        unsafe {
            lif_step_encoded(
                &E9_REFLEXES_PRIMITIVE_INDEX_LIF,
                E9_REFLEXES_PRIMITIVE_INDEX_ENC,
                E9_REFLEXES_PRIMITIVE_INDEX_BIAS,
                &net.e9_reflexes_primitive_index_in,
                &[],
                &[],
                &mut net.e9_reflexes_primitive_index_v,
                &mut net.e9_reflexes_primitive_index_r,
                &mut net.e9_reflexes_primitive_index_p,
                &mut [],
                &mut net.e9_reflexes_primitive_index_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E9_REFLEXES_PRIMITIVE_INDEX_COLS,
            &net.e9_reflexes_primitive_index_spk,
            &mut net.e9_reflexes_primitive_index_acc,
        );
        for r in 0..1 {
            net.lp4_u[1 + r] = net.e9_reflexes_primitive_index_acc[r];
        }
        for r in 0..1 {
            net.lp4_u[2 + r] = net.e9_reflexes_primitive_index_acc[1 + r];
        }
    }
    // reflexes.finger[middle] (ensemble, 200 neurons)
    {
        net.e10_reflexes_finger_middle_in = [0.0; 1];
        for r in 0..1 {
            net.e10_reflexes_finger_middle_in[r] += net.lp0_x[31 + r];
        }
        unsafe {
            lif_step_encoded(
                &E10_REFLEXES_FINGER_MIDDLE_LIF,
                E10_REFLEXES_FINGER_MIDDLE_ENC,
                E10_REFLEXES_FINGER_MIDDLE_BIAS,
                &net.e10_reflexes_finger_middle_in,
                &[],
                &[],
                &mut net.e10_reflexes_finger_middle_v,
                &mut net.e10_reflexes_finger_middle_r,
                &mut net.e10_reflexes_finger_middle_p,
                &mut [],
                &mut net.e10_reflexes_finger_middle_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E10_REFLEXES_FINGER_MIDDLE_COLS,
            &net.e10_reflexes_finger_middle_spk,
            &mut net.e10_reflexes_finger_middle_acc,
        );
        for r in 0..1 {
            net.lp0_u[33 + r] = net.e10_reflexes_finger_middle_acc[r];
        }
    }
    // reflexes.osc[middle].osc (ensemble, 200 neurons)
    {
        net.e11_reflexes_osc_middle_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e11_reflexes_osc_middle_osc_in[r] += net.lp1_x[12 + r];
        }
        for r in 0..2 {
            net.e11_reflexes_osc_middle_osc_in[r] += net.lp1_x[14 + r];
        }
        for r in 0..2 {
            net.e11_reflexes_osc_middle_osc_in[r] += net.lp1_x[16 + r];
        }
        unsafe {
            lif_step_encoded(
                &E11_REFLEXES_OSC_MIDDLE_OSC_LIF,
                E11_REFLEXES_OSC_MIDDLE_OSC_ENC,
                E11_REFLEXES_OSC_MIDDLE_OSC_BIAS,
                &net.e11_reflexes_osc_middle_osc_in,
                &[],
                &[],
                &mut net.e11_reflexes_osc_middle_osc_v,
                &mut net.e11_reflexes_osc_middle_osc_r,
                &mut net.e11_reflexes_osc_middle_osc_p,
                &mut [],
                &mut net.e11_reflexes_osc_middle_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E11_REFLEXES_OSC_MIDDLE_OSC_COLS,
            &net.e11_reflexes_osc_middle_osc_spk,
            &mut net.e11_reflexes_osc_middle_osc_acc,
        );
        for r in 0..2 {
            net.lp1_u[12 + r] = net.e11_reflexes_osc_middle_osc_acc[r];
        }
        for r in 0..2 {
            net.lp1_u[14 + r] = net.e11_reflexes_osc_middle_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp0_u[32 + r] = net.e11_reflexes_osc_middle_osc_acc[4 + r];
        }
    }
    // reflexes.primitive[middle] (ensemble, 200 neurons)
    {
        net.e12_reflexes_primitive_middle_in = [0.0; 1];
        for r in 0..1 {
            net.e12_reflexes_primitive_middle_in[r] += net.lp0_x[34 + r];
        }
        unsafe {
            lif_step_encoded(
                &E12_REFLEXES_PRIMITIVE_MIDDLE_LIF,
                E12_REFLEXES_PRIMITIVE_MIDDLE_ENC,
                E12_REFLEXES_PRIMITIVE_MIDDLE_BIAS,
                &net.e12_reflexes_primitive_middle_in,
                &[],
                &[],
                &mut net.e12_reflexes_primitive_middle_v,
                &mut net.e12_reflexes_primitive_middle_r,
                &mut net.e12_reflexes_primitive_middle_p,
                &mut [],
                &mut net.e12_reflexes_primitive_middle_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E12_REFLEXES_PRIMITIVE_MIDDLE_COLS,
            &net.e12_reflexes_primitive_middle_spk,
            &mut net.e12_reflexes_primitive_middle_acc,
        );
        for r in 0..1 {
            net.lp4_u[3 + r] = net.e12_reflexes_primitive_middle_acc[r];
        }
        for r in 0..1 {
            net.lp4_u[4 + r] = net.e12_reflexes_primitive_middle_acc[1 + r];
        }
    }
    // reflexes.finger[ring] (ensemble, 200 neurons)
    {
        net.e13_reflexes_finger_ring_in = [0.0; 1];
        for r in 0..1 {
            net.e13_reflexes_finger_ring_in[r] += net.lp0_x[35 + r];
        }
        unsafe {
            lif_step_encoded(
                &E13_REFLEXES_FINGER_RING_LIF,
                E13_REFLEXES_FINGER_RING_ENC,
                E13_REFLEXES_FINGER_RING_BIAS,
                &net.e13_reflexes_finger_ring_in,
                &[],
                &[],
                &mut net.e13_reflexes_finger_ring_v,
                &mut net.e13_reflexes_finger_ring_r,
                &mut net.e13_reflexes_finger_ring_p,
                &mut [],
                &mut net.e13_reflexes_finger_ring_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E13_REFLEXES_FINGER_RING_COLS,
            &net.e13_reflexes_finger_ring_spk,
            &mut net.e13_reflexes_finger_ring_acc,
        );
        for r in 0..1 {
            net.lp0_u[37 + r] = net.e13_reflexes_finger_ring_acc[r];
        }
    }
    // reflexes.osc[ring].osc (ensemble, 200 neurons)
    {
        net.e14_reflexes_osc_ring_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e14_reflexes_osc_ring_osc_in[r] += net.lp1_x[18 + r];
        }
        for r in 0..2 {
            net.e14_reflexes_osc_ring_osc_in[r] += net.lp1_x[20 + r];
        }
        for r in 0..2 {
            net.e14_reflexes_osc_ring_osc_in[r] += net.lp1_x[22 + r];
        }
        unsafe {
            lif_step_encoded(
                &E14_REFLEXES_OSC_RING_OSC_LIF,
                E14_REFLEXES_OSC_RING_OSC_ENC,
                E14_REFLEXES_OSC_RING_OSC_BIAS,
                &net.e14_reflexes_osc_ring_osc_in,
                &[],
                &[],
                &mut net.e14_reflexes_osc_ring_osc_v,
                &mut net.e14_reflexes_osc_ring_osc_r,
                &mut net.e14_reflexes_osc_ring_osc_p,
                &mut [],
                &mut net.e14_reflexes_osc_ring_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E14_REFLEXES_OSC_RING_OSC_COLS,
            &net.e14_reflexes_osc_ring_osc_spk,
            &mut net.e14_reflexes_osc_ring_osc_acc,
        );
        for r in 0..2 {
            net.lp1_u[18 + r] = net.e14_reflexes_osc_ring_osc_acc[r];
        }
        for r in 0..2 {
            net.lp1_u[20 + r] = net.e14_reflexes_osc_ring_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp0_u[36 + r] = net.e14_reflexes_osc_ring_osc_acc[4 + r];
        }
    }
    // reflexes.primitive[ring] (ensemble, 200 neurons)
    {
        net.e15_reflexes_primitive_ring_in = [0.0; 1];
        for r in 0..1 {
            net.e15_reflexes_primitive_ring_in[r] += net.lp0_x[38 + r];
        }
        unsafe {
            lif_step_encoded(
                &E15_REFLEXES_PRIMITIVE_RING_LIF,
                E15_REFLEXES_PRIMITIVE_RING_ENC,
                E15_REFLEXES_PRIMITIVE_RING_BIAS,
                &net.e15_reflexes_primitive_ring_in,
                &[],
                &[],
                &mut net.e15_reflexes_primitive_ring_v,
                &mut net.e15_reflexes_primitive_ring_r,
                &mut net.e15_reflexes_primitive_ring_p,
                &mut [],
                &mut net.e15_reflexes_primitive_ring_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E15_REFLEXES_PRIMITIVE_RING_COLS,
            &net.e15_reflexes_primitive_ring_spk,
            &mut net.e15_reflexes_primitive_ring_acc,
        );
        for r in 0..1 {
            net.lp4_u[5 + r] = net.e15_reflexes_primitive_ring_acc[r];
        }
    }
    // reflexes.finger[pinky] (ensemble, 200 neurons)
    {
        net.e16_reflexes_finger_pinky_in = [0.0; 1];
        for r in 0..1 {
            net.e16_reflexes_finger_pinky_in[r] += net.lp0_x[39 + r];
        }
        unsafe {
            lif_step_encoded(
                &E16_REFLEXES_FINGER_PINKY_LIF,
                E16_REFLEXES_FINGER_PINKY_ENC,
                E16_REFLEXES_FINGER_PINKY_BIAS,
                &net.e16_reflexes_finger_pinky_in,
                &[],
                &[],
                &mut net.e16_reflexes_finger_pinky_v,
                &mut net.e16_reflexes_finger_pinky_r,
                &mut net.e16_reflexes_finger_pinky_p,
                &mut [],
                &mut net.e16_reflexes_finger_pinky_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E16_REFLEXES_FINGER_PINKY_COLS,
            &net.e16_reflexes_finger_pinky_spk,
            &mut net.e16_reflexes_finger_pinky_acc,
        );
        for r in 0..1 {
            net.lp0_u[41 + r] = net.e16_reflexes_finger_pinky_acc[r];
        }
    }
    // reflexes.osc[pinky].osc (ensemble, 200 neurons)
    {
        net.e17_reflexes_osc_pinky_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e17_reflexes_osc_pinky_osc_in[r] += net.lp1_x[24 + r];
        }
        for r in 0..2 {
            net.e17_reflexes_osc_pinky_osc_in[r] += net.lp1_x[26 + r];
        }
        for r in 0..2 {
            net.e17_reflexes_osc_pinky_osc_in[r] += net.lp1_x[28 + r];
        }
        unsafe {
            lif_step_encoded(
                &E17_REFLEXES_OSC_PINKY_OSC_LIF,
                E17_REFLEXES_OSC_PINKY_OSC_ENC,
                E17_REFLEXES_OSC_PINKY_OSC_BIAS,
                &net.e17_reflexes_osc_pinky_osc_in,
                &[],
                &[],
                &mut net.e17_reflexes_osc_pinky_osc_v,
                &mut net.e17_reflexes_osc_pinky_osc_r,
                &mut net.e17_reflexes_osc_pinky_osc_p,
                &mut [],
                &mut net.e17_reflexes_osc_pinky_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E17_REFLEXES_OSC_PINKY_OSC_COLS,
            &net.e17_reflexes_osc_pinky_osc_spk,
            &mut net.e17_reflexes_osc_pinky_osc_acc,
        );
        for r in 0..2 {
            net.lp1_u[24 + r] = net.e17_reflexes_osc_pinky_osc_acc[r];
        }
        for r in 0..2 {
            net.lp1_u[26 + r] = net.e17_reflexes_osc_pinky_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp0_u[40 + r] = net.e17_reflexes_osc_pinky_osc_acc[4 + r];
        }
    }
    // reflexes.primitive[pinky] (ensemble, 200 neurons)
    {
        net.e18_reflexes_primitive_pinky_in = [0.0; 1];
        for r in 0..1 {
            net.e18_reflexes_primitive_pinky_in[r] += net.lp0_x[42 + r];
        }
        unsafe {
            lif_step_encoded(
                &E18_REFLEXES_PRIMITIVE_PINKY_LIF,
                E18_REFLEXES_PRIMITIVE_PINKY_ENC,
                E18_REFLEXES_PRIMITIVE_PINKY_BIAS,
                &net.e18_reflexes_primitive_pinky_in,
                &[],
                &[],
                &mut net.e18_reflexes_primitive_pinky_v,
                &mut net.e18_reflexes_primitive_pinky_r,
                &mut net.e18_reflexes_primitive_pinky_p,
                &mut [],
                &mut net.e18_reflexes_primitive_pinky_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E18_REFLEXES_PRIMITIVE_PINKY_COLS,
            &net.e18_reflexes_primitive_pinky_spk,
            &mut net.e18_reflexes_primitive_pinky_acc,
        );
        for r in 0..1 {
            net.lp4_u[6 + r] = net.e18_reflexes_primitive_pinky_acc[r];
        }
    }
    snnc_runtime::synapse::lowpass(
        0.951229424500714f64,
        0.04877057549928599f64,
        &mut net.lp4_x,
        &net.lp4_u,
    );
    snnc_runtime::synapse::lowpass(
        0.9801986733067553f64,
        0.0198013266932447f64,
        &mut net.lp3_x,
        &net.lp3_u,
    );
    snnc_runtime::synapse::lowpass(
        0.9048374180359595f64,
        0.09516258196404043f64,
        &mut net.lp2_x,
        &net.lp2_u,
    );
    snnc_runtime::synapse::lowpass(
        0.9900498337491681f64,
        0.009950166250831947f64,
        &mut net.lp1_x,
        &net.lp1_u,
    );
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.lp0_x,
        &net.lp0_u,
    );
    // probe `classification.cls`
    {
        let raw: [F; 5] = core::array::from_fn(|r| net.e1_classification_cls_acc[5 + r]);
        net.probe0_classification_cls = raw;
    }
    // probe `hand_activation`
    {
        let raw: [F; 5] = core::array::from_fn(|r| {
            net.e3_classification_hand_acc[5 + r]
        });
        net.probe1_hand_activation = raw;
    }
    // probe `commands`
    {
        let raw: [F; 7] = core::array::from_fn(|r| net.outputs.command[r]);
        net.probe2_commands = raw;
    }
}
impl snnc_runtime::Model for Network {
    const NAME: &'static str = NAME;
    const DT: f64 = DT;
    const NEURONS: usize = 5300;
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
            input: "label",
            size: 5,
            index: 0,
            label: None,
        },
        snnc_runtime::Channel {
            input: "label",
            size: 5,
            index: 1,
            label: None,
        },
        snnc_runtime::Channel {
            input: "label",
            size: 5,
            index: 2,
            label: None,
        },
        snnc_runtime::Channel {
            input: "label",
            size: 5,
            index: 3,
            label: None,
        },
        snnc_runtime::Channel {
            input: "label",
            size: 5,
            index: 4,
            label: None,
        },
    ];
    const OUTPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[
        snnc_runtime::Channel {
            input: "command",
            size: 7,
            index: 0,
            label: Some("Right_Hand_Thumb_Flexion"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 7,
            index: 1,
            label: Some("Right_Hand_Index_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 7,
            index: 2,
            label: Some("Right_Hand_Index_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 7,
            index: 3,
            label: Some("Right_Hand_Middle_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 7,
            index: 4,
            label: Some("Right_Hand_Middle_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 7,
            index: 5,
            label: Some("Right_Hand_Ring_Finger"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 7,
            index: 6,
            label: Some("Right_Hand_Pinky"),
        },
    ];
    const INPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "emg",
            size: 8,
            labels: &[],
            meta: &[
                ("ros_topic", "/myo_raw/emg"),
                ("ros_field", "data"),
                ("ros_type", "std_msgs/Int8MultiArray"),
                (
                    "description",
                    "raw sEMG of the Myo armband's 8 channels (int8), held between its 200 Hz samples",
                ),
            ],
        },
        snnc_runtime::Port {
            name: "label",
            size: 5,
            labels: &[],
            meta: &[
                (
                    "description",
                    "training labels (thumb, index, middle, ring, pinky); only the dataset replay drives them",
                ),
            ],
        },
    ];
    const OUTPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "command",
            size: 7,
            labels: &[
                "Right_Hand_Thumb_Flexion",
                "Right_Hand_Index_Finger_Distal",
                "Right_Hand_Index_Finger_Proximal",
                "Right_Hand_Middle_Finger_Distal",
                "Right_Hand_Middle_Finger_Proximal",
                "Right_Hand_Ring_Finger",
                "Right_Hand_Pinky",
            ],
            meta: &[
                ("ros_topic", "/right_hand/joint_trajectory"),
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
            c if c < 13 => {
                if let Some(x) = self.inputs.label.get_mut(c - 8) {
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
        let lists: [usize; 19] = [
            self.e0_classification_emg_in_spk.len(),
            self.e1_classification_cls_spk.len(),
            self.e2_classification_refined_spk.len(),
            self.e3_classification_hand_spk.len(),
            self.e4_reflexes_finger_thumb_spk.len(),
            self.e5_reflexes_osc_thumb_osc_spk.len(),
            self.e6_reflexes_primitive_thumb_spk.len(),
            self.e7_reflexes_finger_index_spk.len(),
            self.e8_reflexes_osc_index_osc_spk.len(),
            self.e9_reflexes_primitive_index_spk.len(),
            self.e10_reflexes_finger_middle_spk.len(),
            self.e11_reflexes_osc_middle_osc_spk.len(),
            self.e12_reflexes_primitive_middle_spk.len(),
            self.e13_reflexes_finger_ring_spk.len(),
            self.e14_reflexes_osc_ring_osc_spk.len(),
            self.e15_reflexes_primitive_ring_spk.len(),
            self.e16_reflexes_finger_pinky_spk.len(),
            self.e17_reflexes_osc_pinky_osc_spk.len(),
            self.e18_reflexes_primitive_pinky_spk.len(),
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
