/// The precision this network was compiled for.
pub type F = f64;
/// Step in seconds.
pub const DT: f64 = 0.001f64;
/// The model's name.
pub const NAME: &str = "softgrasp";
/// Probe CSV columns after `t`, in the order of [`Network::probe_values`].
pub const PROBE_COLUMNS: [&str; 23] = [
    "contact[Right_Hand_Thumb_Flexion]",
    "correction_y[Right_Hand_Thumb_Flexion]",
    "contact[Right_Hand_Index_Finger_Distal]",
    "correction_y[Right_Hand_Index_Finger_Distal]",
    "contact[Right_Hand_Index_Finger_Proximal]",
    "correction_y[Right_Hand_Index_Finger_Proximal]",
    "contact[Right_Hand_Middle_Finger_Proximal]",
    "correction_y[Right_Hand_Middle_Finger_Proximal]",
    "contact[Right_Hand_Middle_Finger_Distal]",
    "correction_y[Right_Hand_Middle_Finger_Distal]",
    "activation[0]",
    "activation[1]",
    "activation[2]",
    "activation[3]",
    "commands[0]",
    "commands[1]",
    "commands[2]",
    "commands[3]",
    "commands[4]",
    "commands[5]",
    "commands[6]",
    "commands[7]",
    "commands[8]",
];
#[cfg(target_endian = "big")]
compile_error!("the constant pool is little-endian");
static BLOB: snnc_runtime::blob::Aligned<[u8; 1293296]> = snnc_runtime::blob::Aligned(
    *include_bytes!("constants.bin"),
);
/// Fused outgoing columns of `primitives.hand[cylinder].osc.osc` (spike height folded in).
static E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(0) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.hand[cylinder].state` (spike height folded in).
static E1_PRIMITIVES_HAND_CYLINDER_STATE_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(11200) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.hand[pinch].osc.osc` (spike height folded in).
static E2_PRIMITIVES_HAND_PINCH_OSC_OSC_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(22400) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.hand[pinch].state` (spike height folded in).
static E3_PRIMITIVES_HAND_PINCH_STATE_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(33600) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.hand[sphere].osc.osc` (spike height folded in).
static E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(44800) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.hand[sphere].state` (spike height folded in).
static E5_PRIMITIVES_HAND_SPHERE_STATE_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(56000) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.hand[rest].osc.osc` (spike height folded in).
static E6_PRIMITIVES_HAND_REST_OSC_OSC_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(67200) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.hand[rest].state` (spike height folded in).
static E7_PRIMITIVES_HAND_REST_STATE_COLS: &[[F; 7]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(78400) as *const [[F; 7]; 200])
};
/// Fused outgoing columns of `primitives.finger[thumb].error` (spike height folded in).
static E8_PRIMITIVES_FINGER_THUMB_ERROR_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(89600) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `primitives.finger[thumb].act` (spike height folded in).
static E9_PRIMITIVES_FINGER_THUMB_ACT_COLS: &[[F; 3]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(91200) as *const [[F; 3]; 200])
};
/// Fused outgoing columns of `primitives.finger[thumb_opposition].error` (spike height folded in).
static E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(96000) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `primitives.finger[thumb_opposition].act` (spike height folded in).
static E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_COLS: &[[F; 3]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(97600) as *const [[F; 3]; 200])
};
/// Fused outgoing columns of `primitives.finger[index].error` (spike height folded in).
static E12_PRIMITIVES_FINGER_INDEX_ERROR_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(102400) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `primitives.finger[index].act` (spike height folded in).
static E13_PRIMITIVES_FINGER_INDEX_ACT_COLS: &[[F; 4]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(104000) as *const [[F; 4]; 200])
};
/// Fused outgoing columns of `primitives.finger[middle].error` (spike height folded in).
static E14_PRIMITIVES_FINGER_MIDDLE_ERROR_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(110400) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `primitives.finger[middle].act` (spike height folded in).
static E15_PRIMITIVES_FINGER_MIDDLE_ACT_COLS: &[[F; 4]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(112000) as *const [[F; 4]; 200])
};
/// Fused outgoing columns of `primitives.finger[ring].error` (spike height folded in).
static E16_PRIMITIVES_FINGER_RING_ERROR_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(118400) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `primitives.finger[ring].act` (spike height folded in).
static E17_PRIMITIVES_FINGER_RING_ACT_COLS: &[[F; 3]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(120000) as *const [[F; 3]; 200])
};
/// Fused outgoing columns of `primitives.finger[pinky].error` (spike height folded in).
static E18_PRIMITIVES_FINGER_PINKY_ERROR_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(124800) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `primitives.finger[pinky].act` (spike height folded in).
static E19_PRIMITIVES_FINGER_PINKY_ACT_COLS: &[[F; 3]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(126400) as *const [[F; 3]; 200])
};
/// Fused outgoing columns of `primitives.finger[finger_spread].error` (spike height folded in).
static E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(131200) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `primitives.finger[finger_spread].act` (spike height folded in).
static E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_COLS: &[[F; 3]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(132800) as *const [[F; 3]; 200])
};
/// Fused outgoing columns of `reflexes.opening` (spike height folded in).
static E22_REFLEXES_OPENING_COLS: &[[F; 12]; 350] = unsafe {
    &*(BLOB.0.as_ptr().add(137600) as *const [[F; 12]; 350])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Thumb_Flexion].motion` (spike height folded in).
static E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_COLS: &[[F; 3]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(171200) as *const [[F; 3]; 400])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Thumb_Flexion].inter` (spike height folded in).
static E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(180800) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Thumb_Flexion].speed` (spike height folded in).
static E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_COLS: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(182400) as *const [[F; 1]; 100])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Index_Finger_Distal].motion` (spike height folded in).
static E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_COLS: &[[F; 3]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(183232) as *const [[F; 3]; 400])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Index_Finger_Distal].inter` (spike height folded in).
static E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(192832) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Index_Finger_Distal].speed` (spike height folded in).
static E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_COLS: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(194432) as *const [[F; 1]; 100])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Index_Finger_Proximal].motion` (spike height folded in).
static E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_COLS: &[[F; 3]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(195264) as *const [[F; 3]; 400])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Index_Finger_Proximal].inter` (spike height folded in).
static E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(204864) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Index_Finger_Proximal].speed` (spike height folded in).
static E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_COLS: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(206464) as *const [[F; 1]; 100])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion` (spike height folded in).
static E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_COLS: &[[F; 3]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(207296) as *const [[F; 3]; 400])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter` (spike height folded in).
static E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(216896) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed` (spike height folded in).
static E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_COLS: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(218496) as *const [[F; 1]; 100])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Middle_Finger_Distal].motion` (spike height folded in).
static E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_COLS: &[[F; 3]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(219328) as *const [[F; 3]; 400])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Middle_Finger_Distal].inter` (spike height folded in).
static E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(228928) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.contact[Right_Hand_Middle_Finger_Distal].speed` (spike height folded in).
static E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_COLS: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(230528) as *const [[F; 1]; 100])
};
/// Fused outgoing columns of `reflexes.gate[Right_Hand_Thumb_Flexion].inhib` (spike height folded in).
static E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(231360) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Thumb_Flexion].error` (spike height folded in).
static E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_COLS: &[[F; 3]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(232960) as *const [[F; 3]; 500])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state` (spike height folded in).
static E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_COLS: &[[F; 2]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(244992) as *const [[F; 2]; 1000])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state` (spike height folded in).
static E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_COLS: &[[F; 2]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(260992) as *const [[F; 2]; 1200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Thumb_Flexion].out` (spike height folded in).
static E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_COLS: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(280192) as *const [[F; 1]; 470])
};
/// Fused outgoing columns of `reflexes.gate[Right_Hand_Index_Finger_Distal].inhib` (spike height folded in).
static E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(283968) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Distal].error` (spike height folded in).
static E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_COLS: &[[F; 3]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(285568) as *const [[F; 3]; 500])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state` (spike height folded in).
static E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_COLS: &[[F; 2]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(297600) as *const [[F; 2]; 1000])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state` (spike height folded in).
static E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_COLS: &[[F; 2]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(313600) as *const [[F; 2]; 1200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Distal].out` (spike height folded in).
static E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_COLS: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(332800) as *const [[F; 1]; 470])
};
/// Fused outgoing columns of `reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib` (spike height folded in).
static E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(336576) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Proximal].error` (spike height folded in).
static E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_COLS: &[[F; 3]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(338176) as *const [[F; 3]; 500])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state` (spike height folded in).
static E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_COLS: &[[F; 2]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(350208) as *const [[F; 2]; 1000])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state` (spike height folded in).
static E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_COLS: &[[F; 2]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(366208) as *const [[F; 2]; 1200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Index_Finger_Proximal].out` (spike height folded in).
static E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_COLS: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(385408) as *const [[F; 1]; 470])
};
/// Fused outgoing columns of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib` (spike height folded in).
static E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(389184) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Proximal].error` (spike height folded in).
static E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_COLS: &[[F; 3]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(390784) as *const [[F; 3]; 500])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state` (spike height folded in).
static E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_COLS: &[[F; 2]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(402816) as *const [[F; 2]; 1000])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state` (spike height folded in).
static E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_COLS: &[[F; 2]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(418816) as *const [[F; 2]; 1200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Proximal].out` (spike height folded in).
static E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_COLS: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(438016) as *const [[F; 1]; 470])
};
/// Fused outgoing columns of `reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib` (spike height folded in).
static E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_COLS: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(441792) as *const [[F; 1]; 200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Distal].error` (spike height folded in).
static E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_COLS: &[[F; 3]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(443392) as *const [[F; 3]; 500])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state` (spike height folded in).
static E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_COLS: &[[F; 2]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(455424) as *const [[F; 2]; 1000])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state` (spike height folded in).
static E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_COLS: &[[F; 2]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(471424) as *const [[F; 2]; 1200])
};
/// Fused outgoing columns of `reflexes.control[Right_Hand_Middle_Finger_Distal].out` (spike height folded in).
static E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_COLS: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(490624) as *const [[F; 1]; 470])
};
/// Weights of `activate[0] -> primitives.hand[cylinder].start` (by pre column).
static C12_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494400) as *const [[F; 1]; 1])
};
/// Weights of `activate[1] -> primitives.hand[pinch].start` (by pre column).
static C25_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494464) as *const [[F; 1]; 1])
};
/// Weights of `activate[2] -> primitives.hand[sphere].start` (by pre column).
static C38_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494528) as *const [[F; 1]; 1])
};
/// Weights of `activate[3] -> primitives.hand[rest].start` (by pre column).
static C51_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494592) as *const [[F; 1]; 1])
};
/// Weights of `position[0] -> reflexes.contact[Right_Hand_Thumb_Flexion].position` (by pre column).
static C150_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494656) as *const [[F; 1]; 1])
};
/// Weights of `position[2] -> reflexes.contact[Right_Hand_Index_Finger_Distal].position` (by pre column).
static C162_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494720) as *const [[F; 1]; 1])
};
/// Weights of `position[3] -> reflexes.contact[Right_Hand_Index_Finger_Proximal].position` (by pre column).
static C174_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494784) as *const [[F; 1]; 1])
};
/// Weights of `position[5] -> reflexes.contact[Right_Hand_Middle_Finger_Proximal].position` (by pre column).
static C186_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494848) as *const [[F; 1]; 1])
};
/// Weights of `position[4] -> reflexes.contact[Right_Hand_Middle_Finger_Distal].position` (by pre column).
static C198_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494912) as *const [[F; 1]; 1])
};
/// Weights of `effort[0] -> reflexes.contact[Right_Hand_Thumb_Flexion].effort` (by pre column).
static C151_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(494976) as *const [[F; 1]; 1])
};
/// Weights of `effort[2] -> reflexes.contact[Right_Hand_Index_Finger_Distal].effort` (by pre column).
static C163_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495040) as *const [[F; 1]; 1])
};
/// Weights of `effort[3] -> reflexes.contact[Right_Hand_Index_Finger_Proximal].effort` (by pre column).
static C175_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495104) as *const [[F; 1]; 1])
};
/// Weights of `effort[5] -> reflexes.contact[Right_Hand_Middle_Finger_Proximal].effort` (by pre column).
static C187_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495168) as *const [[F; 1]; 1])
};
/// Weights of `effort[4] -> reflexes.contact[Right_Hand_Middle_Finger_Distal].effort` (by pre column).
static C199_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495232) as *const [[F; 1]; 1])
};
/// Weights of `effort[0] -> reflexes.control[Right_Hand_Thumb_Flexion].effort` (by pre column).
static C227_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495296) as *const [[F; 1]; 1])
};
/// Weights of `effort[2] -> reflexes.control[Right_Hand_Index_Finger_Distal].effort` (by pre column).
static C256_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495360) as *const [[F; 1]; 1])
};
/// Weights of `effort[3] -> reflexes.control[Right_Hand_Index_Finger_Proximal].effort` (by pre column).
static C285_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495424) as *const [[F; 1]; 1])
};
/// Weights of `effort[5] -> reflexes.control[Right_Hand_Middle_Finger_Proximal].effort` (by pre column).
static C314_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495488) as *const [[F; 1]; 1])
};
/// Weights of `effort[4] -> reflexes.control[Right_Hand_Middle_Finger_Distal].effort` (by pre column).
static C343_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495552) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[cylinder].start -> primitives.hand[cylinder].osc.start` (by pre column).
static C8_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495616) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[cylinder].opening -> reflexes.opening` (by pre column).
static C131_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495680) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[cylinder].osc.start -> primitives.hand[cylinder].osc.kick` (by pre column).
static C2_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495744) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[cylinder].osc.start -> primitives.hand[cylinder].osc.kick #2` (by pre column).
static C3_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495808) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[cylinder].osc.u -> primitives.hand[cylinder].state` (by pre column).
static C9_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495872) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[cylinder].osc.active -> primitives.hand[cylinder].state` (by pre column).
static C10_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(495936) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[cylinder].osc.opening -> primitives.hand[cylinder].opening` (by pre column).
static C11_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496000) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[cylinder].osc.kick -> primitives.hand[cylinder].osc.osc` (by pre column).
static C4_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496064) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[pinch].start -> primitives.hand[pinch].osc.start` (by pre column).
static C21_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496128) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[pinch].opening -> reflexes.opening` (by pre column).
static C132_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496192) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[pinch].osc.start -> primitives.hand[pinch].osc.kick` (by pre column).
static C15_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496256) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[pinch].osc.start -> primitives.hand[pinch].osc.kick #2` (by pre column).
static C16_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496320) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[pinch].osc.u -> primitives.hand[pinch].state` (by pre column).
static C22_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496384) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[pinch].osc.active -> primitives.hand[pinch].state` (by pre column).
static C23_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496448) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[pinch].osc.opening -> primitives.hand[pinch].opening` (by pre column).
static C24_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496512) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[pinch].osc.kick -> primitives.hand[pinch].osc.osc` (by pre column).
static C17_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496576) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[sphere].start -> primitives.hand[sphere].osc.start` (by pre column).
static C34_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496640) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[sphere].opening -> reflexes.opening` (by pre column).
static C133_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496704) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[sphere].osc.start -> primitives.hand[sphere].osc.kick` (by pre column).
static C28_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496768) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[sphere].osc.start -> primitives.hand[sphere].osc.kick #2` (by pre column).
static C29_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496832) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[sphere].osc.u -> primitives.hand[sphere].state` (by pre column).
static C35_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496896) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[sphere].osc.active -> primitives.hand[sphere].state` (by pre column).
static C36_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(496960) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[sphere].osc.opening -> primitives.hand[sphere].opening` (by pre column).
static C37_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497024) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[sphere].osc.kick -> primitives.hand[sphere].osc.osc` (by pre column).
static C30_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497088) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[rest].start -> primitives.hand[rest].osc.start` (by pre column).
static C47_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497152) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[rest].opening -> reflexes.opening` (by pre column).
static C134_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497216) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[rest].osc.start -> primitives.hand[rest].osc.kick` (by pre column).
static C41_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497280) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[rest].osc.start -> primitives.hand[rest].osc.kick #2` (by pre column).
static C42_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497344) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[rest].osc.u -> primitives.hand[rest].state` (by pre column).
static C48_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497408) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[rest].osc.active -> primitives.hand[rest].state` (by pre column).
static C49_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497472) as *const [[F; 2]; 1])
};
/// Weights of `primitives.hand[rest].osc.opening -> primitives.hand[rest].opening` (by pre column).
static C50_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497536) as *const [[F; 1]; 1])
};
/// Weights of `primitives.hand[rest].osc.kick -> primitives.hand[rest].osc.osc` (by pre column).
static C43_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497600) as *const [[F; 2]; 1])
};
/// Weights of `primitives.finger[thumb].u -> primitives.finger[thumb].error` (by pre column).
static C52_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497664) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[thumb].inhibit -> primitives.finger[thumb].error.neurons` (by pre column).
static C56_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497728) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[thumb].open -> primitives.finger[thumb].error` (by pre column).
static C57_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497792) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[thumb_opposition].u -> primitives.finger[thumb_opposition].error` (by pre column).
static C62_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497856) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[thumb_opposition].inhibit -> primitives.finger[thumb_opposition].error.neurons` (by pre column).
static C66_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497920) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[thumb_opposition].open -> primitives.finger[thumb_opposition].error` (by pre column).
static C67_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(497984) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[index].u -> primitives.finger[index].error` (by pre column).
static C72_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498048) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[index].inhibit -> primitives.finger[index].error.neurons` (by pre column).
static C76_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498112) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[index].open -> primitives.finger[index].error` (by pre column).
static C77_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498176) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[middle].u -> primitives.finger[middle].error` (by pre column).
static C82_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498240) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[middle].inhibit -> primitives.finger[middle].error.neurons` (by pre column).
static C86_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498304) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[middle].open -> primitives.finger[middle].error` (by pre column).
static C87_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498368) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[ring].u -> primitives.finger[ring].error` (by pre column).
static C92_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498432) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[ring].inhibit -> primitives.finger[ring].error.neurons` (by pre column).
static C96_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498496) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[ring].open -> primitives.finger[ring].error` (by pre column).
static C97_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498560) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[pinky].u -> primitives.finger[pinky].error` (by pre column).
static C102_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498624) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[pinky].inhibit -> primitives.finger[pinky].error.neurons` (by pre column).
static C106_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498688) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[pinky].open -> primitives.finger[pinky].error` (by pre column).
static C107_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498752) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[finger_spread].u -> primitives.finger[finger_spread].error` (by pre column).
static C112_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498816) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[finger_spread].inhibit -> primitives.finger[finger_spread].error.neurons` (by pre column).
static C116_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498880) as *const [[F; 1]; 1])
};
/// Weights of `primitives.finger[finger_spread].open -> primitives.finger[finger_spread].error` (by pre column).
static C117_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(498944) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Thumb_Flexion].position -> reflexes.contact[Right_Hand_Thumb_Flexion].motion` (by pre column).
static C142_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499008) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Thumb_Flexion].effort -> reflexes.contact[Right_Hand_Thumb_Flexion].inter` (by pre column).
static C144_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499072) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Thumb_Flexion].release -> reflexes.contact[Right_Hand_Thumb_Flexion].inter.neurons` (by pre column).
static C148_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499136) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Thumb_Flexion].contact -> primitives.finger[thumb].inhibit` (by pre column).
static C153_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499200) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Thumb_Flexion].contact -> reflexes.gate[Right_Hand_Thumb_Flexion].contact` (by pre column).
static C205_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499264) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Thumb_Flexion].one -> reflexes.contact[Right_Hand_Thumb_Flexion].inter` (by pre column).
static C145_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499328) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Distal].position -> reflexes.contact[Right_Hand_Index_Finger_Distal].motion` (by pre column).
static C154_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499392) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Distal].effort -> reflexes.contact[Right_Hand_Index_Finger_Distal].inter` (by pre column).
static C156_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499456) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Distal].release -> reflexes.contact[Right_Hand_Index_Finger_Distal].inter.neurons` (by pre column).
static C160_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499520) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Distal].contact -> primitives.finger[index].inhibit` (by pre column).
static C165_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499584) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Distal].contact -> reflexes.gate[Right_Hand_Index_Finger_Distal].contact` (by pre column).
static C233_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499648) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Distal].contact -> reflexes.gate[Right_Hand_Index_Finger_Proximal].contact` (by pre column).
static C262_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499712) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Distal].one -> reflexes.contact[Right_Hand_Index_Finger_Distal].inter` (by pre column).
static C157_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499776) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Proximal].position -> reflexes.contact[Right_Hand_Index_Finger_Proximal].motion` (by pre column).
static C166_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499840) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Proximal].effort -> reflexes.contact[Right_Hand_Index_Finger_Proximal].inter` (by pre column).
static C168_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499904) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Proximal].release -> reflexes.contact[Right_Hand_Index_Finger_Proximal].inter.neurons` (by pre column).
static C172_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(499968) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Proximal].contact -> primitives.finger[index].inhibit` (by pre column).
static C177_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500032) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Proximal].contact -> reflexes.gate[Right_Hand_Index_Finger_Distal].contact` (by pre column).
static C234_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500096) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Proximal].contact -> reflexes.gate[Right_Hand_Index_Finger_Proximal].contact` (by pre column).
static C263_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500160) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Index_Finger_Proximal].one -> reflexes.contact[Right_Hand_Index_Finger_Proximal].inter` (by pre column).
static C169_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500224) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].position -> reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion` (by pre column).
static C178_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500288) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].effort -> reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter` (by pre column).
static C180_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500352) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].release -> reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter.neurons` (by pre column).
static C184_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500416) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].contact -> primitives.finger[middle].inhibit` (by pre column).
static C189_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500480) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].contact -> reflexes.gate[Right_Hand_Middle_Finger_Proximal].contact` (by pre column).
static C291_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500544) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].contact -> reflexes.gate[Right_Hand_Middle_Finger_Distal].contact` (by pre column).
static C320_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500608) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].one -> reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter` (by pre column).
static C181_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500672) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Distal].position -> reflexes.contact[Right_Hand_Middle_Finger_Distal].motion` (by pre column).
static C190_COLS: &[[F; 2]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500736) as *const [[F; 2]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Distal].effort -> reflexes.contact[Right_Hand_Middle_Finger_Distal].inter` (by pre column).
static C192_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500800) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Distal].release -> reflexes.contact[Right_Hand_Middle_Finger_Distal].inter.neurons` (by pre column).
static C196_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500864) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Distal].contact -> primitives.finger[middle].inhibit` (by pre column).
static C201_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500928) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Distal].contact -> reflexes.gate[Right_Hand_Middle_Finger_Proximal].contact` (by pre column).
static C292_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(500992) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Distal].contact -> reflexes.gate[Right_Hand_Middle_Finger_Distal].contact` (by pre column).
static C321_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501056) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.contact[Right_Hand_Middle_Finger_Distal].one -> reflexes.contact[Right_Hand_Middle_Finger_Distal].inter` (by pre column).
static C193_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501120) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Thumb_Flexion].contact -> reflexes.gate[Right_Hand_Thumb_Flexion].inhib.neurons` (by pre column).
static C203_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501184) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Thumb_Flexion].gate -> reflexes.control[Right_Hand_Thumb_Flexion].inhibit` (by pre column).
static C228_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501248) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Thumb_Flexion].tonic -> reflexes.gate[Right_Hand_Thumb_Flexion].inhib` (by pre column).
static C202_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501312) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].target -> reflexes.control[Right_Hand_Thumb_Flexion].error` (by pre column).
static C206_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501376) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].effort -> reflexes.control[Right_Hand_Thumb_Flexion].error` (by pre column).
static C207_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501440) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].inhibit -> reflexes.control[Right_Hand_Thumb_Flexion].error.neurons` (by pre column).
static C222_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501504) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].inhibit -> reflexes.control[Right_Hand_Thumb_Flexion].i_fast.reset` (by pre column).
static C223_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501568) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].inhibit -> reflexes.control[Right_Hand_Thumb_Flexion].i_slow.reset` (by pre column).
static C224_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501632) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].inhibit -> reflexes.control[Right_Hand_Thumb_Flexion].out.neurons` (by pre column).
static C225_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501696) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].y -> command[0]` (by pre column).
static C229_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501760) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.u -> reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state` (by pre column).
static C208_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501824) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.reset -> reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state.neurons` (by pre column).
static C210_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501888) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.value -> reflexes.control[Right_Hand_Thumb_Flexion].out` (by pre column).
static C219_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(501952) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.u -> reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state` (by pre column).
static C213_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502016) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.reset -> reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state.neurons` (by pre column).
static C215_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502080) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.value -> reflexes.control[Right_Hand_Thumb_Flexion].out` (by pre column).
static C220_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502144) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.target[Right_Hand_Thumb_Flexion] -> reflexes.control[Right_Hand_Thumb_Flexion].target` (by pre column).
static C226_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502208) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Index_Finger_Distal].contact -> reflexes.gate[Right_Hand_Index_Finger_Distal].inhib.neurons` (by pre column).
static C231_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502272) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Index_Finger_Distal].gate -> reflexes.control[Right_Hand_Index_Finger_Distal].inhibit` (by pre column).
static C257_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502336) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Index_Finger_Distal].tonic -> reflexes.gate[Right_Hand_Index_Finger_Distal].inhib` (by pre column).
static C230_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502400) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].target -> reflexes.control[Right_Hand_Index_Finger_Distal].error` (by pre column).
static C235_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502464) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].effort -> reflexes.control[Right_Hand_Index_Finger_Distal].error` (by pre column).
static C236_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502528) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Distal].error.neurons` (by pre column).
static C251_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502592) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.reset` (by pre column).
static C252_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502656) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.reset` (by pre column).
static C253_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502720) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Distal].out.neurons` (by pre column).
static C254_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502784) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].y -> command[2]` (by pre column).
static C258_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502848) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.u -> reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state` (by pre column).
static C237_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502912) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.reset -> reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state.neurons` (by pre column).
static C239_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(502976) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.value -> reflexes.control[Right_Hand_Index_Finger_Distal].out` (by pre column).
static C248_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503040) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.u -> reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state` (by pre column).
static C242_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503104) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.reset -> reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state.neurons` (by pre column).
static C244_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503168) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.value -> reflexes.control[Right_Hand_Index_Finger_Distal].out` (by pre column).
static C249_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503232) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.target[Right_Hand_Index_Finger_Distal] -> reflexes.control[Right_Hand_Index_Finger_Distal].target` (by pre column).
static C255_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503296) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Index_Finger_Proximal].contact -> reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib.neurons` (by pre column).
static C260_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503360) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Index_Finger_Proximal].gate -> reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit` (by pre column).
static C286_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503424) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Index_Finger_Proximal].tonic -> reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib` (by pre column).
static C259_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503488) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].target -> reflexes.control[Right_Hand_Index_Finger_Proximal].error` (by pre column).
static C264_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503552) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].effort -> reflexes.control[Right_Hand_Index_Finger_Proximal].error` (by pre column).
static C265_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503616) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Proximal].error.neurons` (by pre column).
static C280_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503680) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.reset` (by pre column).
static C281_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503744) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.reset` (by pre column).
static C282_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503808) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Index_Finger_Proximal].out.neurons` (by pre column).
static C283_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503872) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].y -> command[3]` (by pre column).
static C287_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(503936) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.u -> reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state` (by pre column).
static C266_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504000) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.reset -> reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state.neurons` (by pre column).
static C268_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504064) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.value -> reflexes.control[Right_Hand_Index_Finger_Proximal].out` (by pre column).
static C277_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504128) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.u -> reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state` (by pre column).
static C271_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504192) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.reset -> reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state.neurons` (by pre column).
static C273_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504256) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.value -> reflexes.control[Right_Hand_Index_Finger_Proximal].out` (by pre column).
static C278_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504320) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.target[Right_Hand_Index_Finger_Proximal] -> reflexes.control[Right_Hand_Index_Finger_Proximal].target` (by pre column).
static C284_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504384) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].contact -> reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib.neurons` (by pre column).
static C289_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504448) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].gate -> reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit` (by pre column).
static C315_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504512) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].tonic -> reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib` (by pre column).
static C288_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504576) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].target -> reflexes.control[Right_Hand_Middle_Finger_Proximal].error` (by pre column).
static C293_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504640) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].effort -> reflexes.control[Right_Hand_Middle_Finger_Proximal].error` (by pre column).
static C294_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504704) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Proximal].error.neurons` (by pre column).
static C309_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504768) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.reset` (by pre column).
static C310_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504832) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.reset` (by pre column).
static C311_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504896) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Proximal].out.neurons` (by pre column).
static C312_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(504960) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].y -> command[5]` (by pre column).
static C316_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505024) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.u -> reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state` (by pre column).
static C295_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505088) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.reset -> reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state.neurons` (by pre column).
static C297_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505152) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.value -> reflexes.control[Right_Hand_Middle_Finger_Proximal].out` (by pre column).
static C306_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505216) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.u -> reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state` (by pre column).
static C300_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505280) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.reset -> reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state.neurons` (by pre column).
static C302_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505344) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.value -> reflexes.control[Right_Hand_Middle_Finger_Proximal].out` (by pre column).
static C307_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505408) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.target[Right_Hand_Middle_Finger_Proximal] -> reflexes.control[Right_Hand_Middle_Finger_Proximal].target` (by pre column).
static C313_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505472) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Middle_Finger_Distal].contact -> reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib.neurons` (by pre column).
static C318_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505536) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Middle_Finger_Distal].gate -> reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit` (by pre column).
static C344_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505600) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.gate[Right_Hand_Middle_Finger_Distal].tonic -> reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib` (by pre column).
static C317_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505664) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].target -> reflexes.control[Right_Hand_Middle_Finger_Distal].error` (by pre column).
static C322_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505728) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].effort -> reflexes.control[Right_Hand_Middle_Finger_Distal].error` (by pre column).
static C323_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505792) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Distal].error.neurons` (by pre column).
static C338_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505856) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.reset` (by pre column).
static C339_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505920) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.reset` (by pre column).
static C340_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(505984) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit -> reflexes.control[Right_Hand_Middle_Finger_Distal].out.neurons` (by pre column).
static C341_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506048) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].y -> command[4]` (by pre column).
static C345_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506112) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.u -> reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state` (by pre column).
static C324_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506176) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.reset -> reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state.neurons` (by pre column).
static C326_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506240) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.value -> reflexes.control[Right_Hand_Middle_Finger_Distal].out` (by pre column).
static C335_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506304) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.u -> reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state` (by pre column).
static C329_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506368) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.reset -> reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state.neurons` (by pre column).
static C331_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506432) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.value -> reflexes.control[Right_Hand_Middle_Finger_Distal].out` (by pre column).
static C336_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506496) as *const [[F; 1]; 1])
};
/// Weights of `reflexes.target[Right_Hand_Middle_Finger_Distal] -> reflexes.control[Right_Hand_Middle_Finger_Distal].target` (by pre column).
static C342_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(506560) as *const [[F; 1]; 1])
};
/// Scaled encoders (gain / radius) of `primitives.hand[cylinder].osc.osc`.
static E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(506624) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[cylinder].osc.osc`.
static E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(509824) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[cylinder].osc.osc`.
static E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(511424) as *const [F; 200])
};
const E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.729512967610949e-23f64,
    quiet_s: 4.470765760734921e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8333338728466329f64,
        level: (-1.203452211616482f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.hand[cylinder].state`.
static E1_PRIMITIVES_HAND_CYLINDER_STATE_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(513024) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[cylinder].state`.
static E1_PRIMITIVES_HAND_CYLINDER_STATE_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(516224) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[cylinder].state`.
static E1_PRIMITIVES_HAND_CYLINDER_STATE_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(517824) as *const [F; 200])
};
const E1_PRIMITIVES_HAND_CYLINDER_STATE_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 5.343559128618296e-23f64,
    quiet_s: 1.186038481097434e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.6896273538230075f64,
        level: (-1.193259212715312f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.hand[pinch].osc.osc`.
static E2_PRIMITIVES_HAND_PINCH_OSC_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(519424) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[pinch].osc.osc`.
static E2_PRIMITIVES_HAND_PINCH_OSC_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(522624) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[pinch].osc.osc`.
static E2_PRIMITIVES_HAND_PINCH_OSC_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(524224) as *const [F; 200])
};
const E2_PRIMITIVES_HAND_PINCH_OSC_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.893277881903067e-23f64,
    quiet_s: 7.757378987515247e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8332686072712819f64,
        level: (-1.2878033604731682f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.hand[pinch].state`.
static E3_PRIMITIVES_HAND_PINCH_STATE_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(525824) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[pinch].state`.
static E3_PRIMITIVES_HAND_PINCH_STATE_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(529024) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[pinch].state`.
static E3_PRIMITIVES_HAND_PINCH_STATE_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(530624) as *const [F; 200])
};
const E3_PRIMITIVES_HAND_PINCH_STATE_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.523058107282716e-23f64,
    quiet_s: 2.3207842799980237e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.6896322238776464f64,
        level: (-1.2519355657633977f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.hand[sphere].osc.osc`.
static E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(532224) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[sphere].osc.osc`.
static E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(535424) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[sphere].osc.osc`.
static E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(537024) as *const [F; 200])
};
const E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 6.269953772115644e-24f64,
    quiet_s: 2.702710757061122e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8333021557297795f64,
        level: (-1.2052335006618022f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.hand[sphere].state`.
static E5_PRIMITIVES_HAND_SPHERE_STATE_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(538624) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[sphere].state`.
static E5_PRIMITIVES_HAND_SPHERE_STATE_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(541824) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[sphere].state`.
static E5_PRIMITIVES_HAND_SPHERE_STATE_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(543424) as *const [F; 200])
};
const E5_PRIMITIVES_HAND_SPHERE_STATE_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.3082976046205287e-23f64,
    quiet_s: 1.230291584231663e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.6896409672568823f64,
        level: (-1.2456191413031568f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.hand[rest].osc.osc`.
static E6_PRIMITIVES_HAND_REST_OSC_OSC_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(545024) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[rest].osc.osc`.
static E6_PRIMITIVES_HAND_REST_OSC_OSC_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(548224) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[rest].osc.osc`.
static E6_PRIMITIVES_HAND_REST_OSC_OSC_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(549824) as *const [F; 200])
};
const E6_PRIMITIVES_HAND_REST_OSC_OSC_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.939993297608984e-23f64,
    quiet_s: 2.647206569421435e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.8333297078436165f64,
        level: (-1.246291030500727f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.hand[rest].state`.
static E7_PRIMITIVES_HAND_REST_STATE_ENC: &[[F; 2]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(551424) as *const [[F; 2]; 200])
};
/// Bias currents of `primitives.hand[rest].state`.
static E7_PRIMITIVES_HAND_REST_STATE_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(554624) as *const [F; 200])
};
/// Initial voltages of `primitives.hand[rest].state`.
static E7_PRIMITIVES_HAND_REST_STATE_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(556224) as *const [F; 200])
};
const E7_PRIMITIVES_HAND_REST_STATE_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.0130526831009097e-22f64,
    quiet_s: 2.796321772736954e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.6896114282117713f64,
        level: (-1.1882295034628458f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[thumb].error`.
static E8_PRIMITIVES_FINGER_THUMB_ERROR_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(557824) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[thumb].error`.
static E8_PRIMITIVES_FINGER_THUMB_ERROR_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(559424) as *const [F; 200])
};
/// Gains of `primitives.finger[thumb].error` (scale inputs into its neurons).
static E8_PRIMITIVES_FINGER_THUMB_ERROR_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(561024) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[thumb].error`.
static E8_PRIMITIVES_FINGER_THUMB_ERROR_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(562624) as *const [F; 200])
};
const E8_PRIMITIVES_FINGER_THUMB_ERROR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.0796280581692297e-23f64,
    quiet_s: 1.0796280581692297e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2653759983600923f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[thumb].act`.
static E9_PRIMITIVES_FINGER_THUMB_ACT_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(564224) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[thumb].act`.
static E9_PRIMITIVES_FINGER_THUMB_ACT_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(565824) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[thumb].act`.
static E9_PRIMITIVES_FINGER_THUMB_ACT_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(567424) as *const [F; 200])
};
const E9_PRIMITIVES_FINGER_THUMB_ACT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.0222183597924104e-22f64,
    quiet_s: 1.9620959700555375e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.1595530455515537f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[thumb_opposition].error`.
static E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(569024) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[thumb_opposition].error`.
static E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(570624) as *const [F; 200])
};
/// Gains of `primitives.finger[thumb_opposition].error` (scale inputs into its neurons).
static E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(572224) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[thumb_opposition].error`.
static E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(573824) as *const [F; 200])
};
const E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 8.899832922435769e-23f64,
    quiet_s: 8.899832922435769e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2362312684704544f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[thumb_opposition].act`.
static E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(575424) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[thumb_opposition].act`.
static E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(577024) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[thumb_opposition].act`.
static E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(578624) as *const [F; 200])
};
const E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 3.196256232082336e-23f64,
    quiet_s: 9.049953856018354e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2406764217767814f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[index].error`.
static E12_PRIMITIVES_FINGER_INDEX_ERROR_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(580224) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[index].error`.
static E12_PRIMITIVES_FINGER_INDEX_ERROR_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(581824) as *const [F; 200])
};
/// Gains of `primitives.finger[index].error` (scale inputs into its neurons).
static E12_PRIMITIVES_FINGER_INDEX_ERROR_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(583424) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[index].error`.
static E12_PRIMITIVES_FINGER_INDEX_ERROR_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(585024) as *const [F; 200])
};
const E12_PRIMITIVES_FINGER_INDEX_ERROR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.006165540437886e-22f64,
    quiet_s: 1.006165540437886e-22f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2846978155604307f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[index].act`.
static E13_PRIMITIVES_FINGER_INDEX_ACT_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(586624) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[index].act`.
static E13_PRIMITIVES_FINGER_INDEX_ACT_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(588224) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[index].act`.
static E13_PRIMITIVES_FINGER_INDEX_ACT_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(589824) as *const [F; 200])
};
const E13_PRIMITIVES_FINGER_INDEX_ACT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.6163599785459657e-23f64,
    quiet_s: 3.9364021142039696e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.237064235678307f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[middle].error`.
static E14_PRIMITIVES_FINGER_MIDDLE_ERROR_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(591424) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[middle].error`.
static E14_PRIMITIVES_FINGER_MIDDLE_ERROR_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(593024) as *const [F; 200])
};
/// Gains of `primitives.finger[middle].error` (scale inputs into its neurons).
static E14_PRIMITIVES_FINGER_MIDDLE_ERROR_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(594624) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[middle].error`.
static E14_PRIMITIVES_FINGER_MIDDLE_ERROR_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(596224) as *const [F; 200])
};
const E14_PRIMITIVES_FINGER_MIDDLE_ERROR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.2329539965029288e-23f64,
    quiet_s: 1.2329539965029288e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2668710705941841f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[middle].act`.
static E15_PRIMITIVES_FINGER_MIDDLE_ACT_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(597824) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[middle].act`.
static E15_PRIMITIVES_FINGER_MIDDLE_ACT_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(599424) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[middle].act`.
static E15_PRIMITIVES_FINGER_MIDDLE_ACT_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(601024) as *const [F; 200])
};
const E15_PRIMITIVES_FINGER_MIDDLE_ACT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.254467404584471e-22f64,
    quiet_s: 2.4265765731080865e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2803173118113338f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[ring].error`.
static E16_PRIMITIVES_FINGER_RING_ERROR_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(602624) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[ring].error`.
static E16_PRIMITIVES_FINGER_RING_ERROR_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(604224) as *const [F; 200])
};
/// Gains of `primitives.finger[ring].error` (scale inputs into its neurons).
static E16_PRIMITIVES_FINGER_RING_ERROR_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(605824) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[ring].error`.
static E16_PRIMITIVES_FINGER_RING_ERROR_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(607424) as *const [F; 200])
};
const E16_PRIMITIVES_FINGER_RING_ERROR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 6.215728910819638e-23f64,
    quiet_s: 6.215728910819638e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2366806679020557f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[ring].act`.
static E17_PRIMITIVES_FINGER_RING_ACT_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(609024) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[ring].act`.
static E17_PRIMITIVES_FINGER_RING_ACT_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(610624) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[ring].act`.
static E17_PRIMITIVES_FINGER_RING_ACT_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(612224) as *const [F; 200])
};
const E17_PRIMITIVES_FINGER_RING_ACT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.4804105933704445e-22f64,
    quiet_s: 2.511630791852071e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2274125020648057f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[pinky].error`.
static E18_PRIMITIVES_FINGER_PINKY_ERROR_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(613824) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[pinky].error`.
static E18_PRIMITIVES_FINGER_PINKY_ERROR_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(615424) as *const [F; 200])
};
/// Gains of `primitives.finger[pinky].error` (scale inputs into its neurons).
static E18_PRIMITIVES_FINGER_PINKY_ERROR_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(617024) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[pinky].error`.
static E18_PRIMITIVES_FINGER_PINKY_ERROR_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(618624) as *const [F; 200])
};
const E18_PRIMITIVES_FINGER_PINKY_ERROR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.247106068269021e-23f64,
    quiet_s: 4.247106068269021e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2164857099761996f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[pinky].act`.
static E19_PRIMITIVES_FINGER_PINKY_ACT_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(620224) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[pinky].act`.
static E19_PRIMITIVES_FINGER_PINKY_ACT_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(621824) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[pinky].act`.
static E19_PRIMITIVES_FINGER_PINKY_ACT_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(623424) as *const [F; 200])
};
const E19_PRIMITIVES_FINGER_PINKY_ACT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.3121570348903366e-22f64,
    quiet_s: 5.0000289140125896e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2282763608354923f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[finger_spread].error`.
static E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(625024) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[finger_spread].error`.
static E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(626624) as *const [F; 200])
};
/// Gains of `primitives.finger[finger_spread].error` (scale inputs into its neurons).
static E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(628224) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[finger_spread].error`.
static E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(629824) as *const [F; 200])
};
const E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.9117286459502826e-24f64,
    quiet_s: 2.9117286459502826e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2624906950799801f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `primitives.finger[finger_spread].act`.
static E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(631424) as *const [[F; 1]; 200])
};
/// Bias currents of `primitives.finger[finger_spread].act`.
static E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(633024) as *const [F; 200])
};
/// Initial voltages of `primitives.finger[finger_spread].act`.
static E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(634624) as *const [F; 200])
};
const E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 9.714521390372518e-24f64,
    quiet_s: 1.9357925881563077e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.291797147550799f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.opening`.
static E22_REFLEXES_OPENING_ENC: &[[F; 1]; 350] = unsafe {
    &*(BLOB.0.as_ptr().add(636224) as *const [[F; 1]; 350])
};
/// Bias currents of `reflexes.opening`.
static E22_REFLEXES_OPENING_BIAS: &[F; 350] = unsafe {
    &*(BLOB.0.as_ptr().add(639040) as *const [F; 350])
};
/// Initial voltages of `reflexes.opening`.
static E22_REFLEXES_OPENING_V0: &[F; 350] = unsafe {
    &*(BLOB.0.as_ptr().add(641856) as *const [F; 350])
};
const E22_REFLEXES_OPENING_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.791423467167746e-24f64,
    quiet_s: 1.5237290864429746e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2527007807248554f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Thumb_Flexion].motion`.
static E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(644672) as *const [[F; 2]; 400])
};
/// Bias currents of `reflexes.contact[Right_Hand_Thumb_Flexion].motion`.
static E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(651072) as *const [F; 400])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Thumb_Flexion].motion`.
static E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(654272) as *const [F; 400])
};
const E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.386770695539868e-23f64,
    quiet_s: 2.4103351397481406e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.499997724422017f64,
        level: (-1.2028587520481413f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Thumb_Flexion].inter`.
static E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(657472) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.contact[Right_Hand_Thumb_Flexion].inter`.
static E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(659072) as *const [F; 200])
};
/// Gains of `reflexes.contact[Right_Hand_Thumb_Flexion].inter` (scale inputs into its neurons).
static E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(660672) as *const [F; 200])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Thumb_Flexion].inter`.
static E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(662272) as *const [F; 200])
};
const E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 6.243029270675201e-23f64,
    quiet_s: 3.1215146353376005e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-0.11341218529775669f64),
        slack: 4.884981308350689e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Thumb_Flexion].speed`.
static E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_ENC: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(663872) as *const [[F; 1]; 100])
};
/// Bias currents of `reflexes.contact[Right_Hand_Thumb_Flexion].speed`.
static E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_BIAS: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(664704) as *const [F; 100])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Thumb_Flexion].speed`.
static E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_V0: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(665536) as *const [F; 100])
};
const E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 3.408660955892185e-23f64,
    quiet_s: 1.9259055407585187e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 2.000001907348633f64,
        level: (-0.02929010177167415f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Index_Finger_Distal].motion`.
static E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(666368) as *const [[F; 2]; 400])
};
/// Bias currents of `reflexes.contact[Right_Hand_Index_Finger_Distal].motion`.
static E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(672768) as *const [F; 400])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Index_Finger_Distal].motion`.
static E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(675968) as *const [F; 400])
};
const E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.4922923789794514e-23f64,
    quiet_s: 5.547642153944854e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.4999981680943916f64,
        level: (-1.262579270103623f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Index_Finger_Distal].inter`.
static E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(679168) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.contact[Right_Hand_Index_Finger_Distal].inter`.
static E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(680768) as *const [F; 200])
};
/// Gains of `reflexes.contact[Right_Hand_Index_Finger_Distal].inter` (scale inputs into its neurons).
static E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(682368) as *const [F; 200])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Index_Finger_Distal].inter`.
static E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(683968) as *const [F; 200])
};
const E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.928739402214024e-23f64,
    quiet_s: 1.464369701107012e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-0.1402285206050113f64),
        slack: 4.884981308350689e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Index_Finger_Distal].speed`.
static E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_ENC: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(685568) as *const [[F; 1]; 100])
};
/// Bias currents of `reflexes.contact[Right_Hand_Index_Finger_Distal].speed`.
static E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_BIAS: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(686400) as *const [F; 100])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Index_Finger_Distal].speed`.
static E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_V0: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(687232) as *const [F; 100])
};
const E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.6630456285251157e-23f64,
    quiet_s: 1.1390452437627088e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 2.000001907348633f64,
        level: (-0.011482715464393618f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Index_Finger_Proximal].motion`.
static E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(688064) as *const [[F; 2]; 400])
};
/// Bias currents of `reflexes.contact[Right_Hand_Index_Finger_Proximal].motion`.
static E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(694464) as *const [F; 400])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Index_Finger_Proximal].motion`.
static E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(697664) as *const [F; 400])
};
const E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.0563216224881938e-22f64,
    quiet_s: 1.7116014009686055e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.4999854201438531f64,
        level: (-1.3015969918228927f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Index_Finger_Proximal].inter`.
static E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(700864) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.contact[Right_Hand_Index_Finger_Proximal].inter`.
static E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(702464) as *const [F; 200])
};
/// Gains of `reflexes.contact[Right_Hand_Index_Finger_Proximal].inter` (scale inputs into its neurons).
static E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(704064) as *const [F; 200])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Index_Finger_Proximal].inter`.
static E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(705664) as *const [F; 200])
};
const E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 6.1724790498567e-23f64,
    quiet_s: 3.08623952492835e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-0.13414827073038177f64),
        slack: 4.884981308350689e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Index_Finger_Proximal].speed`.
static E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_ENC: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(707264) as *const [[F; 1]; 100])
};
/// Bias currents of `reflexes.contact[Right_Hand_Index_Finger_Proximal].speed`.
static E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_BIAS: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(708096) as *const [F; 100])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Index_Finger_Proximal].speed`.
static E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_V0: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(708928) as *const [F; 100])
};
const E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 3.865048705573286e-23f64,
    quiet_s: 1.0887538242005412e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 2.000001907348633f64,
        level: (-0.0180138040521273f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion`.
static E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(709760) as *const [[F; 2]; 400])
};
/// Bias currents of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion`.
static E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(716160) as *const [F; 400])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion`.
static E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(719360) as *const [F; 400])
};
const E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.0730955168675027e-22f64,
    quiet_s: 1.5837749886489427e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.49999063745234706f64,
        level: (-1.2684931601908187f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter`.
static E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(722560) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter`.
static E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(724160) as *const [F; 200])
};
/// Gains of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter` (scale inputs into its neurons).
static E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(725760) as *const [F; 200])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter`.
static E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(727360) as *const [F; 200])
};
const E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.850993772505302e-23f64,
    quiet_s: 1.425496886252651e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-0.13760038296732374f64),
        slack: 4.884981308350689e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed`.
static E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_ENC: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(728960) as *const [[F; 1]; 100])
};
/// Bias currents of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed`.
static E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_BIAS: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(729792) as *const [F; 100])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed`.
static E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_V0: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(730624) as *const [F; 100])
};
const E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.1298705225775538e-23f64,
    quiet_s: 1.1662660249247778e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 2.000001907348633f64,
        level: (-0.024929684678366905f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Middle_Finger_Distal].motion`.
static E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_ENC: &[[F; 2]; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(731456) as *const [[F; 2]; 400])
};
/// Bias currents of `reflexes.contact[Right_Hand_Middle_Finger_Distal].motion`.
static E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(737856) as *const [F; 400])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Middle_Finger_Distal].motion`.
static E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(741056) as *const [F; 400])
};
const E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 5.211919346012252e-23f64,
    quiet_s: 1.1557926028189258e-20f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.49998993656550045f64,
        level: (-1.1957332502202798f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Middle_Finger_Distal].inter`.
static E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(744256) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.contact[Right_Hand_Middle_Finger_Distal].inter`.
static E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(745856) as *const [F; 200])
};
/// Gains of `reflexes.contact[Right_Hand_Middle_Finger_Distal].inter` (scale inputs into its neurons).
static E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(747456) as *const [F; 200])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Middle_Finger_Distal].inter`.
static E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(749056) as *const [F; 200])
};
const E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.859757118068468e-23f64,
    quiet_s: 1.429878559034234e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-0.1271651581764643f64),
        slack: 4.884981308350689e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.contact[Right_Hand_Middle_Finger_Distal].speed`.
static E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_ENC: &[[F; 1]; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(750656) as *const [[F; 1]; 100])
};
/// Bias currents of `reflexes.contact[Right_Hand_Middle_Finger_Distal].speed`.
static E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_BIAS: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(751488) as *const [F; 100])
};
/// Initial voltages of `reflexes.contact[Right_Hand_Middle_Finger_Distal].speed`.
static E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_V0: &[F; 100] = unsafe {
    &*(BLOB.0.as_ptr().add(752320) as *const [F; 100])
};
const E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.528900477554691e-24f64,
    quiet_s: 2.8616722951193305e-21f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 2.000001907348633f64,
        level: (-0.05229238946733493f64),
        slack: 3.9968028886505635e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.gate[Right_Hand_Thumb_Flexion].inhib`.
static E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(753152) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.gate[Right_Hand_Thumb_Flexion].inhib`.
static E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(754752) as *const [F; 200])
};
/// Gains of `reflexes.gate[Right_Hand_Thumb_Flexion].inhib` (scale inputs into its neurons).
static E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(756352) as *const [F; 200])
};
/// Initial voltages of `reflexes.gate[Right_Hand_Thumb_Flexion].inhib`.
static E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(757952) as *const [F; 200])
};
const E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.0627950408006355e-22f64,
    quiet_s: 1.0627950408006355e-22f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.1839879543181822f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Thumb_Flexion].error`.
static E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_ENC: &[[F; 1]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(759552) as *const [[F; 1]; 500])
};
/// Bias currents of `reflexes.control[Right_Hand_Thumb_Flexion].error`.
static E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(763584) as *const [F; 500])
};
/// Gains of `reflexes.control[Right_Hand_Thumb_Flexion].error` (scale inputs into its neurons).
static E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_GAIN: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(767616) as *const [F; 500])
};
/// Initial voltages of `reflexes.control[Right_Hand_Thumb_Flexion].error`.
static E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(771648) as *const [F; 500])
};
const E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.456215307415031e-23f64,
    quiet_s: 1.2427025512358386e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.16666682561238608f64,
        level: (-1.2717279849625995f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state`.
static E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_ENC: &[[F; 1]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(775680) as *const [[F; 1]; 1000])
};
/// Bias currents of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state`.
static E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_BIAS: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(783680) as *const [F; 1000])
};
/// Gains of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state` (scale inputs into its neurons).
static E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_GAIN: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(791680) as *const [F; 1000])
};
/// Initial voltages of `reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state`.
static E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_V0: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(799680) as *const [F; 1000])
};
const E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.593077840399716e-24f64,
    quiet_s: 2.296538920199858e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.3122706093281737f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state`.
static E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_ENC: &[[F; 1]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(807680) as *const [[F; 1]; 1200])
};
/// Bias currents of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state`.
static E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_BIAS: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(817280) as *const [F; 1200])
};
/// Gains of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state` (scale inputs into its neurons).
static E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_GAIN: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(826880) as *const [F; 1200])
};
/// Initial voltages of `reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state`.
static E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_V0: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(836480) as *const [F; 1200])
};
const E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.3772949205271674e-24f64,
    quiet_s: 6.886474602635837e-25f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2711039157875814f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Thumb_Flexion].out`.
static E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_ENC: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(846080) as *const [[F; 1]; 470])
};
/// Bias currents of `reflexes.control[Right_Hand_Thumb_Flexion].out`.
static E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_BIAS: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(849856) as *const [F; 470])
};
/// Gains of `reflexes.control[Right_Hand_Thumb_Flexion].out` (scale inputs into its neurons).
static E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_GAIN: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(853632) as *const [F; 470])
};
/// Initial voltages of `reflexes.control[Right_Hand_Thumb_Flexion].out`.
static E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_V0: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(857408) as *const [F; 470])
};
const E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.1113277242173876e-23f64,
    quiet_s: 2.0556638621086938e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.237740436439633f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.gate[Right_Hand_Index_Finger_Distal].inhib`.
static E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(861184) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.gate[Right_Hand_Index_Finger_Distal].inhib`.
static E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(862784) as *const [F; 200])
};
/// Gains of `reflexes.gate[Right_Hand_Index_Finger_Distal].inhib` (scale inputs into its neurons).
static E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(864384) as *const [F; 200])
};
/// Initial voltages of `reflexes.gate[Right_Hand_Index_Finger_Distal].inhib`.
static E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(865984) as *const [F; 200])
};
const E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.0147093396942097e-22f64,
    quiet_s: 2.0147093396942097e-22f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2250449857900267f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Distal].error`.
static E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_ENC: &[[F; 1]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(867584) as *const [[F; 1]; 500])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Distal].error`.
static E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(871616) as *const [F; 500])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Distal].error` (scale inputs into its neurons).
static E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_GAIN: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(875648) as *const [F; 500])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Distal].error`.
static E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(879680) as *const [F; 500])
};
const E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 8.975530243147329e-24f64,
    quiet_s: 2.189153717840812e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.2439026716278821f64,
        level: (-1.278857217815143f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state`.
static E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_ENC: &[[F; 1]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(883712) as *const [[F; 1]; 1000])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state`.
static E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_BIAS: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(891712) as *const [F; 1000])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state` (scale inputs into its neurons).
static E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_GAIN: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(899712) as *const [F; 1000])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state`.
static E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_V0: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(907712) as *const [F; 1000])
};
const E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.3868198535425417e-23f64,
    quiet_s: 6.934099267712708e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.257342853853755f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state`.
static E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_ENC: &[[F; 1]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(915712) as *const [[F; 1]; 1200])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state`.
static E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_BIAS: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(925312) as *const [F; 1200])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state` (scale inputs into its neurons).
static E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_GAIN: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(934912) as *const [F; 1200])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state`.
static E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_V0: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(944512) as *const [F; 1200])
};
const E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.593855381076194e-24f64,
    quiet_s: 3.796927690538097e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.307906837612425f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Distal].out`.
static E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_ENC: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(954112) as *const [[F; 1]; 470])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Distal].out`.
static E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_BIAS: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(957888) as *const [F; 470])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Distal].out` (scale inputs into its neurons).
static E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_GAIN: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(961664) as *const [F; 470])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Distal].out`.
static E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_V0: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(965440) as *const [F; 470])
};
const E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 8.518453106113316e-24f64,
    quiet_s: 4.259226553056658e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2525367182080833f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib`.
static E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(969216) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib`.
static E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(970816) as *const [F; 200])
};
/// Gains of `reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib` (scale inputs into its neurons).
static E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(972416) as *const [F; 200])
};
/// Initial voltages of `reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib`.
static E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(974016) as *const [F; 200])
};
const E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.1729565510265082e-23f64,
    quiet_s: 2.1729565510265082e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.2239578437204601f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Proximal].error`.
static E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_ENC: &[[F; 1]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(975616) as *const [[F; 1]; 500])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Proximal].error`.
static E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(979648) as *const [F; 500])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Proximal].error` (scale inputs into its neurons).
static E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_GAIN: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(983680) as *const [F; 500])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Proximal].error`.
static E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(987712) as *const [F; 500])
};
const E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 4.920296101491956e-22f64,
    quiet_s: 8.945992911803555e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.18181835521351208f64,
        level: (-1.2907259383936327f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state`.
static E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_ENC: &[[F; 1]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(991744) as *const [[F; 1]; 1000])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state`.
static E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_BIAS: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(999744) as *const [F; 1000])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state` (scale inputs into its neurons).
static E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_GAIN: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1007744) as *const [F; 1000])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state`.
static E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_V0: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1015744) as *const [F; 1000])
};
const E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.459133364208267e-24f64,
    quiet_s: 3.729566682104133e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2783692015719301f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state`.
static E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_ENC: &[[F; 1]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1023744) as *const [[F; 1]; 1200])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state`.
static E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_BIAS: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1033344) as *const [F; 1200])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state` (scale inputs into its neurons).
static E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_GAIN: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1042944) as *const [F; 1200])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state`.
static E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_V0: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1052544) as *const [F; 1200])
};
const E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.5486803765471002e-23f64,
    quiet_s: 7.743401882735501e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.3083848580387514f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Index_Finger_Proximal].out`.
static E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_ENC: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1062144) as *const [[F; 1]; 470])
};
/// Bias currents of `reflexes.control[Right_Hand_Index_Finger_Proximal].out`.
static E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_BIAS: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1065920) as *const [F; 470])
};
/// Gains of `reflexes.control[Right_Hand_Index_Finger_Proximal].out` (scale inputs into its neurons).
static E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_GAIN: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1069696) as *const [F; 470])
};
/// Initial voltages of `reflexes.control[Right_Hand_Index_Finger_Proximal].out`.
static E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_V0: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1073472) as *const [F; 470])
};
const E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.9848650262826742e-23f64,
    quiet_s: 9.924325131413371e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2874171667485748f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib`.
static E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1077248) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib`.
static E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1078848) as *const [F; 200])
};
/// Gains of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib` (scale inputs into its neurons).
static E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1080448) as *const [F; 200])
};
/// Initial voltages of `reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib`.
static E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1082048) as *const [F; 200])
};
const E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 7.977771600215879e-23f64,
    quiet_s: 7.977771600215879e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.192132926928385f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Proximal].error`.
static E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_ENC: &[[F; 1]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1083648) as *const [[F; 1]; 500])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Proximal].error`.
static E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1087680) as *const [F; 500])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Proximal].error` (scale inputs into its neurons).
static E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_GAIN: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1091712) as *const [F; 500])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Proximal].error`.
static E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1095744) as *const [F; 500])
};
const E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.526726272506512e-22f64,
    quiet_s: 2.77586595001184e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.18181835521351208f64,
        level: (-1.2931308984014702f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state`.
static E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_ENC: &[[F; 1]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1099776) as *const [[F; 1]; 1000])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state`.
static E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_BIAS: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1107776) as *const [F; 1000])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state` (scale inputs into its neurons).
static E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_GAIN: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1115776) as *const [F; 1000])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state`.
static E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_V0: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1123776) as *const [F; 1000])
};
const E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.2978850596214838e-23f64,
    quiet_s: 1.1489425298107419e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.3076549898288419f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state`.
static E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_ENC: &[[F; 1]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1131776) as *const [[F; 1]; 1200])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state`.
static E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_BIAS: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1141376) as *const [F; 1200])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state` (scale inputs into its neurons).
static E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_GAIN: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1150976) as *const [F; 1200])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state`.
static E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_V0: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1160576) as *const [F; 1200])
};
const E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.2269579484632626e-24f64,
    quiet_s: 6.134789742316313e-25f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2728677199495457f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Proximal].out`.
static E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_ENC: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1170176) as *const [[F; 1]; 470])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Proximal].out`.
static E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_BIAS: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1173952) as *const [F; 470])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Proximal].out` (scale inputs into its neurons).
static E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_GAIN: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1177728) as *const [F; 470])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Proximal].out`.
static E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_V0: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1181504) as *const [F; 470])
};
const E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.107196107941578e-23f64,
    quiet_s: 5.53598053970789e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.3032862860150118f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib`.
static E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_ENC: &[[F; 1]; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1185280) as *const [[F; 1]; 200])
};
/// Bias currents of `reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib`.
static E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_BIAS: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1186880) as *const [F; 200])
};
/// Gains of `reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib` (scale inputs into its neurons).
static E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_GAIN: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1188480) as *const [F; 200])
};
/// Initial voltages of `reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib`.
static E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_V0: &[F; 200] = unsafe {
    &*(BLOB.0.as_ptr().add(1190080) as *const [F; 200])
};
const E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 2.7643087594068913e-23f64,
    quiet_s: 2.7643087594068913e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 1.0000009536743164f64,
        level: (-1.1932742115305592f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Distal].error`.
static E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_ENC: &[[F; 1]; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1191680) as *const [[F; 1]; 500])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Distal].error`.
static E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_BIAS: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1195712) as *const [F; 500])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Distal].error` (scale inputs into its neurons).
static E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_GAIN: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1199744) as *const [F; 500])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Distal].error`.
static E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_V0: &[F; 500] = unsafe {
    &*(BLOB.0.as_ptr().add(1203776) as *const [F; 500])
};
const E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 5.0022524049871704e-23f64,
    quiet_s: 1.2200615621919929e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.2439026716278821f64,
        level: (-1.2463118984101125f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state`.
static E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_ENC: &[[F; 1]; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1207808) as *const [[F; 1]; 1000])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state`.
static E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_BIAS: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1215808) as *const [F; 1000])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state` (scale inputs into its neurons).
static E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_GAIN: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1223808) as *const [F; 1000])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state`.
static E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_V0: &[F; 1000] = unsafe {
    &*(BLOB.0.as_ptr().add(1231808) as *const [F; 1000])
};
const E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.9856695165483355e-23f64,
    quiet_s: 9.928347582741678e-24f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2282252583124873f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state`.
static E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_ENC: &[[F; 1]; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1239808) as *const [[F; 1]; 1200])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state`.
static E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_BIAS: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1249408) as *const [F; 1200])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state` (scale inputs into its neurons).
static E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_GAIN: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1259008) as *const [F; 1200])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state`.
static E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_V0: &[F; 1200] = unsafe {
    &*(BLOB.0.as_ptr().add(1268608) as *const [F; 1200])
};
const E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 1.8039536749417517e-24f64,
    quiet_s: 9.019768374708758e-25f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2688929395200832f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// Scaled encoders (gain / radius) of `reflexes.control[Right_Hand_Middle_Finger_Distal].out`.
static E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_ENC: &[[F; 1]; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1278208) as *const [[F; 1]; 470])
};
/// Bias currents of `reflexes.control[Right_Hand_Middle_Finger_Distal].out`.
static E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_BIAS: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1281984) as *const [F; 470])
};
/// Gains of `reflexes.control[Right_Hand_Middle_Finger_Distal].out` (scale inputs into its neurons).
static E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_GAIN: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1285760) as *const [F; 470])
};
/// Initial voltages of `reflexes.control[Right_Hand_Middle_Finger_Distal].out`.
static E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_V0: &[F; 470] = unsafe {
    &*(BLOB.0.as_ptr().add(1289536) as *const [F; 470])
};
const E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 6.895305540445892e-23f64,
    quiet_s: 3.447652770222946e-23f64,
    rest: Some(snnc_runtime::lif::Rest {
        rho: 0.5000004768371582f64,
        level: (-1.2141657222878934f64),
        slack: 4.440892098500626e-15f64,
    }),
};
/// The model's inputs: set them, then call [`Network::step`]; they hold until changed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// `activate` (4 channels); ros_topic = "/softgrasp/affordance", ros_field = "data", ros_type = "std_msgs/Float64MultiArray", description = "activation signal per hand primitive; a rising edge starts one grasp"
    pub activate: [F; 4],
    /// `position` (9 channels); ros_topic = "/joint_states", ros_field = "position", ros_type = "sensor_msgs/JointState"
    pub position: [F; 9],
    /// `effort` (9 channels); ros_topic = "/joint_states", ros_field = "effort", ros_type = "sensor_msgs/JointState"
    pub effort: [F; 9],
}
impl Inputs {
    pub const ZERO: Inputs = Inputs {
        activate: [0.0; 4],
        position: [0.0; 9],
        effort: [0.0; 9],
    };
    /// Table rows of `activate`, in channel order.
    pub const ACTIVATE_ROWS: [&'static str; 4] = ["cylinder", "pinch", "sphere", "rest"];
    pub const ACTIVATE_CYLINDER: usize = 0;
    pub const ACTIVATE_PINCH: usize = 1;
    pub const ACTIVATE_SPHERE: usize = 2;
    pub const ACTIVATE_REST: usize = 3;
    /// Table rows of `position`, in channel order.
    pub const POSITION_ROWS: [&'static str; 9] = [
        "Right_Hand_Thumb_Flexion",
        "Right_Hand_Thumb_Opposition",
        "Right_Hand_Index_Finger_Distal",
        "Right_Hand_Index_Finger_Proximal",
        "Right_Hand_Middle_Finger_Distal",
        "Right_Hand_Middle_Finger_Proximal",
        "Right_Hand_Ring_Finger",
        "Right_Hand_Pinky",
        "Right_Hand_Finger_Spread",
    ];
    pub const POSITION_RIGHT_HAND_THUMB_FLEXION: usize = 0;
    pub const POSITION_RIGHT_HAND_THUMB_OPPOSITION: usize = 1;
    pub const POSITION_RIGHT_HAND_INDEX_FINGER_DISTAL: usize = 2;
    pub const POSITION_RIGHT_HAND_INDEX_FINGER_PROXIMAL: usize = 3;
    pub const POSITION_RIGHT_HAND_MIDDLE_FINGER_DISTAL: usize = 4;
    pub const POSITION_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL: usize = 5;
    pub const POSITION_RIGHT_HAND_RING_FINGER: usize = 6;
    pub const POSITION_RIGHT_HAND_PINKY: usize = 7;
    pub const POSITION_RIGHT_HAND_FINGER_SPREAD: usize = 8;
    /// Table rows of `effort`, in channel order.
    pub const EFFORT_ROWS: [&'static str; 9] = [
        "Right_Hand_Thumb_Flexion",
        "Right_Hand_Thumb_Opposition",
        "Right_Hand_Index_Finger_Distal",
        "Right_Hand_Index_Finger_Proximal",
        "Right_Hand_Middle_Finger_Distal",
        "Right_Hand_Middle_Finger_Proximal",
        "Right_Hand_Ring_Finger",
        "Right_Hand_Pinky",
        "Right_Hand_Finger_Spread",
    ];
    pub const EFFORT_RIGHT_HAND_THUMB_FLEXION: usize = 0;
    pub const EFFORT_RIGHT_HAND_THUMB_OPPOSITION: usize = 1;
    pub const EFFORT_RIGHT_HAND_INDEX_FINGER_DISTAL: usize = 2;
    pub const EFFORT_RIGHT_HAND_INDEX_FINGER_PROXIMAL: usize = 3;
    pub const EFFORT_RIGHT_HAND_MIDDLE_FINGER_DISTAL: usize = 4;
    pub const EFFORT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL: usize = 5;
    pub const EFFORT_RIGHT_HAND_RING_FINGER: usize = 6;
    pub const EFFORT_RIGHT_HAND_PINKY: usize = 7;
    pub const EFFORT_RIGHT_HAND_FINGER_SPREAD: usize = 8;
}
impl Default for Inputs {
    fn default() -> Self {
        Self::ZERO
    }
}
/// The model's outputs after the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// `command` (9 channels); ros_topic = "/right_hand/joint_trajectory", ros_field = "positions", ros_type = "trajectory_msgs/JointTrajectory"
    pub command: [F; 9],
}
impl Outputs {
    pub const ZERO: Outputs = Outputs { command: [0.0; 9] };
    /// Table rows of `command`, in channel order.
    pub const COMMAND_ROWS: [&'static str; 9] = [
        "Right_Hand_Thumb_Flexion",
        "Right_Hand_Thumb_Opposition",
        "Right_Hand_Index_Finger_Distal",
        "Right_Hand_Index_Finger_Proximal",
        "Right_Hand_Middle_Finger_Distal",
        "Right_Hand_Middle_Finger_Proximal",
        "Right_Hand_Ring_Finger",
        "Right_Hand_Pinky",
        "Right_Hand_Finger_Spread",
    ];
    pub const COMMAND_RIGHT_HAND_THUMB_FLEXION: usize = 0;
    pub const COMMAND_RIGHT_HAND_THUMB_OPPOSITION: usize = 1;
    pub const COMMAND_RIGHT_HAND_INDEX_FINGER_DISTAL: usize = 2;
    pub const COMMAND_RIGHT_HAND_INDEX_FINGER_PROXIMAL: usize = 3;
    pub const COMMAND_RIGHT_HAND_MIDDLE_FINGER_DISTAL: usize = 4;
    pub const COMMAND_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL: usize = 5;
    pub const COMMAND_RIGHT_HAND_RING_FINGER: usize = 6;
    pub const COMMAND_RIGHT_HAND_PINKY: usize = 7;
    pub const COMMAND_RIGHT_HAND_FINGER_SPREAD: usize = 8;
}
impl Default for Outputs {
    fn default() -> Self {
        Self::ZERO
    }
}
/// Run-time parameters (`param` in the model): change them between steps
/// without recompiling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// `effort_target[Right_Hand_Thumb_Flexion]`: default 3, range 0..6
    pub effort_target_right_hand_thumb_flexion: f64,
    /// `effort_target[Right_Hand_Index_Finger_Distal]`: default 2, range 0..4.1
    pub effort_target_right_hand_index_finger_distal: f64,
    /// `effort_target[Right_Hand_Index_Finger_Proximal]`: default 2.5, range 0..5.5
    pub effort_target_right_hand_index_finger_proximal: f64,
    /// `effort_target[Right_Hand_Middle_Finger_Proximal]`: default 2.5, range 0..5.5
    pub effort_target_right_hand_middle_finger_proximal: f64,
    /// `effort_target[Right_Hand_Middle_Finger_Distal]`: default 2, range 0..4.1
    pub effort_target_right_hand_middle_finger_distal: f64,
}
impl Params {
    pub const DEFAULT: Params = Params {
        effort_target_right_hand_thumb_flexion: 3.0f64,
        effort_target_right_hand_index_finger_distal: 2.0f64,
        effort_target_right_hand_index_finger_proximal: 2.5f64,
        effort_target_right_hand_middle_finger_proximal: 2.5f64,
        effort_target_right_hand_middle_finger_distal: 2.0f64,
    };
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
    /// delay line (200 steps) of reflexes.contact[Right_Hand_Thumb_Flexion].motion -> reflexes.contact[Right_Hand_Thumb_Flexion].motion (3224 bytes)
    c143_reflexes_contact_right_hand_thumb_flexion_motion_reflexes_contact_right_hand_thumb_flexion_motion_line: snnc_runtime::synapse::Delay<
        F,
        201,
        2,
    >,
    /// delay line (200 steps) of reflexes.contact[Right_Hand_Index_Finger_Distal].motion -> reflexes.contact[Right_Hand_Index_Finger_Distal].motion (3224 bytes)
    c155_reflexes_contact_right_hand_index_finger_distal_motion_reflexes_contact_right_hand_index_finger_distal_motion_line: snnc_runtime::synapse::Delay<
        F,
        201,
        2,
    >,
    /// delay line (200 steps) of reflexes.contact[Right_Hand_Index_Finger_Proximal].motion -> reflexes.contact[Right_Hand_Index_Finger_Proximal].motion (3224 bytes)
    c167_reflexes_contact_right_hand_index_finger_proximal_motion_reflexes_contact_right_hand_index_finger_proximal_motion_line: snnc_runtime::synapse::Delay<
        F,
        201,
        2,
    >,
    /// delay line (200 steps) of reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion -> reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion (3224 bytes)
    c179_reflexes_contact_right_hand_middle_finger_proximal_motion_reflexes_contact_right_hand_middle_finger_proximal_motion_line: snnc_runtime::synapse::Delay<
        F,
        201,
        2,
    >,
    /// delay line (200 steps) of reflexes.contact[Right_Hand_Middle_Finger_Distal].motion -> reflexes.contact[Right_Hand_Middle_Finger_Distal].motion (3224 bytes)
    c191_reflexes_contact_right_hand_middle_finger_distal_motion_reflexes_contact_right_hand_middle_finger_distal_motion_line: snnc_runtime::synapse::Delay<
        F,
        201,
        2,
    >,
    /// inputs (`weighted`) of lowpass group 0 (304 bytes)
    lp0_u: [F; 38],
    /// states (outputs) of lowpass group 0 (304 bytes)
    lp0_x: [F; 38],
    /// inputs (`weighted`) of lowpass group 1 (32 bytes)
    lp1_u: [F; 4],
    /// states (outputs) of lowpass group 1 (32 bytes)
    lp1_x: [F; 4],
    /// inputs (`weighted`) of lowpass group 2 (112 bytes)
    lp2_u: [F; 14],
    /// states (outputs) of lowpass group 2 (112 bytes)
    lp2_x: [F; 14],
    /// inputs (`weighted`) of lowpass group 3 (2328 bytes)
    lp3_u: [F; 291],
    /// states (outputs) of lowpass group 3 (2328 bytes)
    lp3_x: [F; 291],
    /// inputs (`weighted`) of lowpass group 4 (112 bytes)
    lp4_u: [F; 14],
    /// states (outputs) of lowpass group 4 (112 bytes)
    lp4_x: [F; 14],
    /// inputs (`weighted`) of lowpass group 5 (40 bytes)
    lp5_u: [F; 5],
    /// states (outputs) of lowpass group 5 (40 bytes)
    lp5_x: [F; 5],
    /// inputs (`weighted`) of lowpass group 6 (80 bytes)
    lp6_u: [F; 10],
    /// states (outputs) of lowpass group 6 (80 bytes)
    lp6_x: [F; 10],
    /// fused weighted sums of primitives.hand[cylinder].osc.osc (56 bytes)
    e0_primitives_hand_cylinder_osc_osc_acc: [F; 7],
    /// fused weighted sums of primitives.hand[cylinder].state (56 bytes)
    e1_primitives_hand_cylinder_state_acc: [F; 7],
    /// fused weighted sums of primitives.hand[pinch].osc.osc (56 bytes)
    e2_primitives_hand_pinch_osc_osc_acc: [F; 7],
    /// fused weighted sums of primitives.hand[pinch].state (56 bytes)
    e3_primitives_hand_pinch_state_acc: [F; 7],
    /// fused weighted sums of primitives.hand[sphere].osc.osc (56 bytes)
    e4_primitives_hand_sphere_osc_osc_acc: [F; 7],
    /// fused weighted sums of primitives.hand[sphere].state (56 bytes)
    e5_primitives_hand_sphere_state_acc: [F; 7],
    /// fused weighted sums of primitives.hand[rest].osc.osc (56 bytes)
    e6_primitives_hand_rest_osc_osc_acc: [F; 7],
    /// fused weighted sums of primitives.hand[rest].state (56 bytes)
    e7_primitives_hand_rest_state_acc: [F; 7],
    /// fused weighted sums of primitives.finger[thumb].error (8 bytes)
    e8_primitives_finger_thumb_error_acc: [F; 1],
    /// fused weighted sums of primitives.finger[thumb].act (24 bytes)
    e9_primitives_finger_thumb_act_acc: [F; 3],
    /// fused weighted sums of primitives.finger[thumb_opposition].error (8 bytes)
    e10_primitives_finger_thumb_opposition_error_acc: [F; 1],
    /// fused weighted sums of primitives.finger[thumb_opposition].act (24 bytes)
    e11_primitives_finger_thumb_opposition_act_acc: [F; 3],
    /// fused weighted sums of primitives.finger[index].error (8 bytes)
    e12_primitives_finger_index_error_acc: [F; 1],
    /// fused weighted sums of primitives.finger[index].act (32 bytes)
    e13_primitives_finger_index_act_acc: [F; 4],
    /// fused weighted sums of primitives.finger[middle].error (8 bytes)
    e14_primitives_finger_middle_error_acc: [F; 1],
    /// fused weighted sums of primitives.finger[middle].act (32 bytes)
    e15_primitives_finger_middle_act_acc: [F; 4],
    /// fused weighted sums of primitives.finger[ring].error (8 bytes)
    e16_primitives_finger_ring_error_acc: [F; 1],
    /// fused weighted sums of primitives.finger[ring].act (24 bytes)
    e17_primitives_finger_ring_act_acc: [F; 3],
    /// fused weighted sums of primitives.finger[pinky].error (8 bytes)
    e18_primitives_finger_pinky_error_acc: [F; 1],
    /// fused weighted sums of primitives.finger[pinky].act (24 bytes)
    e19_primitives_finger_pinky_act_acc: [F; 3],
    /// fused weighted sums of primitives.finger[finger_spread].error (8 bytes)
    e20_primitives_finger_finger_spread_error_acc: [F; 1],
    /// fused weighted sums of primitives.finger[finger_spread].act (24 bytes)
    e21_primitives_finger_finger_spread_act_acc: [F; 3],
    /// fused weighted sums of reflexes.opening (96 bytes)
    e22_reflexes_opening_acc: [F; 12],
    /// fused weighted sums of reflexes.contact[Right_Hand_Thumb_Flexion].motion (24 bytes)
    e23_reflexes_contact_right_hand_thumb_flexion_motion_acc: [F; 3],
    /// fused weighted sums of reflexes.contact[Right_Hand_Thumb_Flexion].inter (8 bytes)
    e24_reflexes_contact_right_hand_thumb_flexion_inter_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Thumb_Flexion].speed (8 bytes)
    e25_reflexes_contact_right_hand_thumb_flexion_speed_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Index_Finger_Distal].motion (24 bytes)
    e26_reflexes_contact_right_hand_index_finger_distal_motion_acc: [F; 3],
    /// fused weighted sums of reflexes.contact[Right_Hand_Index_Finger_Distal].inter (8 bytes)
    e27_reflexes_contact_right_hand_index_finger_distal_inter_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Index_Finger_Distal].speed (8 bytes)
    e28_reflexes_contact_right_hand_index_finger_distal_speed_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Index_Finger_Proximal].motion (24 bytes)
    e29_reflexes_contact_right_hand_index_finger_proximal_motion_acc: [F; 3],
    /// fused weighted sums of reflexes.contact[Right_Hand_Index_Finger_Proximal].inter (8 bytes)
    e30_reflexes_contact_right_hand_index_finger_proximal_inter_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Index_Finger_Proximal].speed (8 bytes)
    e31_reflexes_contact_right_hand_index_finger_proximal_speed_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion (24 bytes)
    e32_reflexes_contact_right_hand_middle_finger_proximal_motion_acc: [F; 3],
    /// fused weighted sums of reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter (8 bytes)
    e33_reflexes_contact_right_hand_middle_finger_proximal_inter_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed (8 bytes)
    e34_reflexes_contact_right_hand_middle_finger_proximal_speed_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Middle_Finger_Distal].motion (24 bytes)
    e35_reflexes_contact_right_hand_middle_finger_distal_motion_acc: [F; 3],
    /// fused weighted sums of reflexes.contact[Right_Hand_Middle_Finger_Distal].inter (8 bytes)
    e36_reflexes_contact_right_hand_middle_finger_distal_inter_acc: [F; 1],
    /// fused weighted sums of reflexes.contact[Right_Hand_Middle_Finger_Distal].speed (8 bytes)
    e37_reflexes_contact_right_hand_middle_finger_distal_speed_acc: [F; 1],
    /// fused weighted sums of reflexes.gate[Right_Hand_Thumb_Flexion].inhib (8 bytes)
    e38_reflexes_gate_right_hand_thumb_flexion_inhib_acc: [F; 1],
    /// fused weighted sums of reflexes.control[Right_Hand_Thumb_Flexion].error (24 bytes)
    e39_reflexes_control_right_hand_thumb_flexion_error_acc: [F; 3],
    /// fused weighted sums of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state (16 bytes)
    e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state (16 bytes)
    e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Thumb_Flexion].out (8 bytes)
    e42_reflexes_control_right_hand_thumb_flexion_out_acc: [F; 1],
    /// fused weighted sums of reflexes.gate[Right_Hand_Index_Finger_Distal].inhib (8 bytes)
    e43_reflexes_gate_right_hand_index_finger_distal_inhib_acc: [F; 1],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Distal].error (24 bytes)
    e44_reflexes_control_right_hand_index_finger_distal_error_acc: [F; 3],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state (16 bytes)
    e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state (16 bytes)
    e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Distal].out (8 bytes)
    e47_reflexes_control_right_hand_index_finger_distal_out_acc: [F; 1],
    /// fused weighted sums of reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib (8 bytes)
    e48_reflexes_gate_right_hand_index_finger_proximal_inhib_acc: [F; 1],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Proximal].error (24 bytes)
    e49_reflexes_control_right_hand_index_finger_proximal_error_acc: [F; 3],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state (16 bytes)
    e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state (16 bytes)
    e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Index_Finger_Proximal].out (8 bytes)
    e52_reflexes_control_right_hand_index_finger_proximal_out_acc: [F; 1],
    /// fused weighted sums of reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib (8 bytes)
    e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_acc: [F; 1],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Proximal].error (24 bytes)
    e54_reflexes_control_right_hand_middle_finger_proximal_error_acc: [F; 3],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state (16 bytes)
    e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state (16 bytes)
    e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Proximal].out (8 bytes)
    e57_reflexes_control_right_hand_middle_finger_proximal_out_acc: [F; 1],
    /// fused weighted sums of reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib (8 bytes)
    e58_reflexes_gate_right_hand_middle_finger_distal_inhib_acc: [F; 1],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Distal].error (24 bytes)
    e59_reflexes_control_right_hand_middle_finger_distal_error_acc: [F; 3],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state (16 bytes)
    e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state (16 bytes)
    e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_acc: [F; 2],
    /// fused weighted sums of reflexes.control[Right_Hand_Middle_Finger_Distal].out (8 bytes)
    e62_reflexes_control_right_hand_middle_finger_distal_out_acc: [F; 1],
    /// input of command (72 bytes)
    n3_command_in: [F; 9],
    /// input of primitives.hand[cylinder].start (8 bytes)
    n4_primitives_hand_cylinder_start_in: [F; 1],
    /// output of primitives.hand[cylinder].start (8 bytes)
    n4_primitives_hand_cylinder_start_out: [F; 1],
    /// input of primitives.hand[cylinder].opening (8 bytes)
    n5_primitives_hand_cylinder_opening_in: [F; 1],
    /// output of primitives.hand[cylinder].opening (8 bytes)
    n5_primitives_hand_cylinder_opening_out: [F; 1],
    /// input of primitives.hand[cylinder].osc.start (8 bytes)
    n6_primitives_hand_cylinder_osc_start_in: [F; 1],
    /// output of primitives.hand[cylinder].osc.start (8 bytes)
    n6_primitives_hand_cylinder_osc_start_out: [F; 1],
    /// input of primitives.hand[cylinder].osc.u (8 bytes)
    n7_primitives_hand_cylinder_osc_u_in: [F; 1],
    /// output of primitives.hand[cylinder].osc.u (8 bytes)
    n7_primitives_hand_cylinder_osc_u_out: [F; 1],
    /// input of primitives.hand[cylinder].osc.active (8 bytes)
    n8_primitives_hand_cylinder_osc_active_in: [F; 1],
    /// output of primitives.hand[cylinder].osc.active (8 bytes)
    n8_primitives_hand_cylinder_osc_active_out: [F; 1],
    /// input of primitives.hand[cylinder].osc.opening (8 bytes)
    n9_primitives_hand_cylinder_osc_opening_in: [F; 1],
    /// output of primitives.hand[cylinder].osc.opening (8 bytes)
    n9_primitives_hand_cylinder_osc_opening_out: [F; 1],
    /// input of primitives.hand[cylinder].osc.kick (8 bytes)
    n10_primitives_hand_cylinder_osc_kick_in: [F; 1],
    /// output of primitives.hand[cylinder].osc.kick (8 bytes)
    n10_primitives_hand_cylinder_osc_kick_out: [F; 1],
    /// input of primitives.hand[pinch].start (8 bytes)
    n11_primitives_hand_pinch_start_in: [F; 1],
    /// output of primitives.hand[pinch].start (8 bytes)
    n11_primitives_hand_pinch_start_out: [F; 1],
    /// input of primitives.hand[pinch].opening (8 bytes)
    n12_primitives_hand_pinch_opening_in: [F; 1],
    /// output of primitives.hand[pinch].opening (8 bytes)
    n12_primitives_hand_pinch_opening_out: [F; 1],
    /// input of primitives.hand[pinch].osc.start (8 bytes)
    n13_primitives_hand_pinch_osc_start_in: [F; 1],
    /// output of primitives.hand[pinch].osc.start (8 bytes)
    n13_primitives_hand_pinch_osc_start_out: [F; 1],
    /// input of primitives.hand[pinch].osc.u (8 bytes)
    n14_primitives_hand_pinch_osc_u_in: [F; 1],
    /// output of primitives.hand[pinch].osc.u (8 bytes)
    n14_primitives_hand_pinch_osc_u_out: [F; 1],
    /// input of primitives.hand[pinch].osc.active (8 bytes)
    n15_primitives_hand_pinch_osc_active_in: [F; 1],
    /// output of primitives.hand[pinch].osc.active (8 bytes)
    n15_primitives_hand_pinch_osc_active_out: [F; 1],
    /// input of primitives.hand[pinch].osc.opening (8 bytes)
    n16_primitives_hand_pinch_osc_opening_in: [F; 1],
    /// output of primitives.hand[pinch].osc.opening (8 bytes)
    n16_primitives_hand_pinch_osc_opening_out: [F; 1],
    /// input of primitives.hand[pinch].osc.kick (8 bytes)
    n17_primitives_hand_pinch_osc_kick_in: [F; 1],
    /// output of primitives.hand[pinch].osc.kick (8 bytes)
    n17_primitives_hand_pinch_osc_kick_out: [F; 1],
    /// input of primitives.hand[sphere].start (8 bytes)
    n18_primitives_hand_sphere_start_in: [F; 1],
    /// output of primitives.hand[sphere].start (8 bytes)
    n18_primitives_hand_sphere_start_out: [F; 1],
    /// input of primitives.hand[sphere].opening (8 bytes)
    n19_primitives_hand_sphere_opening_in: [F; 1],
    /// output of primitives.hand[sphere].opening (8 bytes)
    n19_primitives_hand_sphere_opening_out: [F; 1],
    /// input of primitives.hand[sphere].osc.start (8 bytes)
    n20_primitives_hand_sphere_osc_start_in: [F; 1],
    /// output of primitives.hand[sphere].osc.start (8 bytes)
    n20_primitives_hand_sphere_osc_start_out: [F; 1],
    /// input of primitives.hand[sphere].osc.u (8 bytes)
    n21_primitives_hand_sphere_osc_u_in: [F; 1],
    /// output of primitives.hand[sphere].osc.u (8 bytes)
    n21_primitives_hand_sphere_osc_u_out: [F; 1],
    /// input of primitives.hand[sphere].osc.active (8 bytes)
    n22_primitives_hand_sphere_osc_active_in: [F; 1],
    /// output of primitives.hand[sphere].osc.active (8 bytes)
    n22_primitives_hand_sphere_osc_active_out: [F; 1],
    /// input of primitives.hand[sphere].osc.opening (8 bytes)
    n23_primitives_hand_sphere_osc_opening_in: [F; 1],
    /// output of primitives.hand[sphere].osc.opening (8 bytes)
    n23_primitives_hand_sphere_osc_opening_out: [F; 1],
    /// input of primitives.hand[sphere].osc.kick (8 bytes)
    n24_primitives_hand_sphere_osc_kick_in: [F; 1],
    /// output of primitives.hand[sphere].osc.kick (8 bytes)
    n24_primitives_hand_sphere_osc_kick_out: [F; 1],
    /// input of primitives.hand[rest].start (8 bytes)
    n25_primitives_hand_rest_start_in: [F; 1],
    /// output of primitives.hand[rest].start (8 bytes)
    n25_primitives_hand_rest_start_out: [F; 1],
    /// input of primitives.hand[rest].opening (8 bytes)
    n26_primitives_hand_rest_opening_in: [F; 1],
    /// output of primitives.hand[rest].opening (8 bytes)
    n26_primitives_hand_rest_opening_out: [F; 1],
    /// input of primitives.hand[rest].osc.start (8 bytes)
    n27_primitives_hand_rest_osc_start_in: [F; 1],
    /// output of primitives.hand[rest].osc.start (8 bytes)
    n27_primitives_hand_rest_osc_start_out: [F; 1],
    /// input of primitives.hand[rest].osc.u (8 bytes)
    n28_primitives_hand_rest_osc_u_in: [F; 1],
    /// output of primitives.hand[rest].osc.u (8 bytes)
    n28_primitives_hand_rest_osc_u_out: [F; 1],
    /// input of primitives.hand[rest].osc.active (8 bytes)
    n29_primitives_hand_rest_osc_active_in: [F; 1],
    /// output of primitives.hand[rest].osc.active (8 bytes)
    n29_primitives_hand_rest_osc_active_out: [F; 1],
    /// input of primitives.hand[rest].osc.opening (8 bytes)
    n30_primitives_hand_rest_osc_opening_in: [F; 1],
    /// output of primitives.hand[rest].osc.opening (8 bytes)
    n30_primitives_hand_rest_osc_opening_out: [F; 1],
    /// input of primitives.hand[rest].osc.kick (8 bytes)
    n31_primitives_hand_rest_osc_kick_in: [F; 1],
    /// output of primitives.hand[rest].osc.kick (8 bytes)
    n31_primitives_hand_rest_osc_kick_out: [F; 1],
    /// input of primitives.finger[thumb].u (8 bytes)
    n32_primitives_finger_thumb_u_in: [F; 1],
    /// output of primitives.finger[thumb].u (8 bytes)
    n32_primitives_finger_thumb_u_out: [F; 1],
    /// input of primitives.finger[thumb].inhibit (8 bytes)
    n33_primitives_finger_thumb_inhibit_in: [F; 1],
    /// output of primitives.finger[thumb].inhibit (8 bytes)
    n33_primitives_finger_thumb_inhibit_out: [F; 1],
    /// input of primitives.finger[thumb].open (8 bytes)
    n34_primitives_finger_thumb_open_in: [F; 1],
    /// output of primitives.finger[thumb].open (8 bytes)
    n34_primitives_finger_thumb_open_out: [F; 1],
    /// input of primitives.finger[thumb_opposition].u (8 bytes)
    n35_primitives_finger_thumb_opposition_u_in: [F; 1],
    /// output of primitives.finger[thumb_opposition].u (8 bytes)
    n35_primitives_finger_thumb_opposition_u_out: [F; 1],
    /// input of primitives.finger[thumb_opposition].inhibit (8 bytes)
    n36_primitives_finger_thumb_opposition_inhibit_in: [F; 1],
    /// output of primitives.finger[thumb_opposition].inhibit (8 bytes)
    n36_primitives_finger_thumb_opposition_inhibit_out: [F; 1],
    /// input of primitives.finger[thumb_opposition].open (8 bytes)
    n37_primitives_finger_thumb_opposition_open_in: [F; 1],
    /// output of primitives.finger[thumb_opposition].open (8 bytes)
    n37_primitives_finger_thumb_opposition_open_out: [F; 1],
    /// input of primitives.finger[index].u (8 bytes)
    n38_primitives_finger_index_u_in: [F; 1],
    /// output of primitives.finger[index].u (8 bytes)
    n38_primitives_finger_index_u_out: [F; 1],
    /// input of primitives.finger[index].inhibit (8 bytes)
    n39_primitives_finger_index_inhibit_in: [F; 1],
    /// output of primitives.finger[index].inhibit (8 bytes)
    n39_primitives_finger_index_inhibit_out: [F; 1],
    /// input of primitives.finger[index].open (8 bytes)
    n40_primitives_finger_index_open_in: [F; 1],
    /// output of primitives.finger[index].open (8 bytes)
    n40_primitives_finger_index_open_out: [F; 1],
    /// input of primitives.finger[middle].u (8 bytes)
    n41_primitives_finger_middle_u_in: [F; 1],
    /// output of primitives.finger[middle].u (8 bytes)
    n41_primitives_finger_middle_u_out: [F; 1],
    /// input of primitives.finger[middle].inhibit (8 bytes)
    n42_primitives_finger_middle_inhibit_in: [F; 1],
    /// output of primitives.finger[middle].inhibit (8 bytes)
    n42_primitives_finger_middle_inhibit_out: [F; 1],
    /// input of primitives.finger[middle].open (8 bytes)
    n43_primitives_finger_middle_open_in: [F; 1],
    /// output of primitives.finger[middle].open (8 bytes)
    n43_primitives_finger_middle_open_out: [F; 1],
    /// input of primitives.finger[ring].u (8 bytes)
    n44_primitives_finger_ring_u_in: [F; 1],
    /// output of primitives.finger[ring].u (8 bytes)
    n44_primitives_finger_ring_u_out: [F; 1],
    /// input of primitives.finger[ring].inhibit (8 bytes)
    n45_primitives_finger_ring_inhibit_in: [F; 1],
    /// output of primitives.finger[ring].inhibit (8 bytes)
    n45_primitives_finger_ring_inhibit_out: [F; 1],
    /// input of primitives.finger[ring].open (8 bytes)
    n46_primitives_finger_ring_open_in: [F; 1],
    /// output of primitives.finger[ring].open (8 bytes)
    n46_primitives_finger_ring_open_out: [F; 1],
    /// input of primitives.finger[pinky].u (8 bytes)
    n47_primitives_finger_pinky_u_in: [F; 1],
    /// output of primitives.finger[pinky].u (8 bytes)
    n47_primitives_finger_pinky_u_out: [F; 1],
    /// input of primitives.finger[pinky].inhibit (8 bytes)
    n48_primitives_finger_pinky_inhibit_in: [F; 1],
    /// output of primitives.finger[pinky].inhibit (8 bytes)
    n48_primitives_finger_pinky_inhibit_out: [F; 1],
    /// input of primitives.finger[pinky].open (8 bytes)
    n49_primitives_finger_pinky_open_in: [F; 1],
    /// output of primitives.finger[pinky].open (8 bytes)
    n49_primitives_finger_pinky_open_out: [F; 1],
    /// input of primitives.finger[finger_spread].u (8 bytes)
    n50_primitives_finger_finger_spread_u_in: [F; 1],
    /// output of primitives.finger[finger_spread].u (8 bytes)
    n50_primitives_finger_finger_spread_u_out: [F; 1],
    /// input of primitives.finger[finger_spread].inhibit (8 bytes)
    n51_primitives_finger_finger_spread_inhibit_in: [F; 1],
    /// output of primitives.finger[finger_spread].inhibit (8 bytes)
    n51_primitives_finger_finger_spread_inhibit_out: [F; 1],
    /// input of primitives.finger[finger_spread].open (8 bytes)
    n52_primitives_finger_finger_spread_open_in: [F; 1],
    /// output of primitives.finger[finger_spread].open (8 bytes)
    n52_primitives_finger_finger_spread_open_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Thumb_Flexion].position (8 bytes)
    n53_reflexes_contact_right_hand_thumb_flexion_position_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Thumb_Flexion].position (8 bytes)
    n53_reflexes_contact_right_hand_thumb_flexion_position_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Thumb_Flexion].effort (8 bytes)
    n54_reflexes_contact_right_hand_thumb_flexion_effort_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Thumb_Flexion].effort (8 bytes)
    n54_reflexes_contact_right_hand_thumb_flexion_effort_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Thumb_Flexion].release (8 bytes)
    n55_reflexes_contact_right_hand_thumb_flexion_release_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Thumb_Flexion].release (8 bytes)
    n55_reflexes_contact_right_hand_thumb_flexion_release_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Thumb_Flexion].contact (8 bytes)
    n56_reflexes_contact_right_hand_thumb_flexion_contact_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Thumb_Flexion].contact (8 bytes)
    n56_reflexes_contact_right_hand_thumb_flexion_contact_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Thumb_Flexion].one (0 bytes)
    n57_reflexes_contact_right_hand_thumb_flexion_one_in: [F; 0],
    /// output of reflexes.contact[Right_Hand_Thumb_Flexion].one (8 bytes)
    n57_reflexes_contact_right_hand_thumb_flexion_one_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Distal].position (8 bytes)
    n58_reflexes_contact_right_hand_index_finger_distal_position_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Distal].position (8 bytes)
    n58_reflexes_contact_right_hand_index_finger_distal_position_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Distal].effort (8 bytes)
    n59_reflexes_contact_right_hand_index_finger_distal_effort_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Distal].effort (8 bytes)
    n59_reflexes_contact_right_hand_index_finger_distal_effort_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Distal].release (8 bytes)
    n60_reflexes_contact_right_hand_index_finger_distal_release_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Distal].release (8 bytes)
    n60_reflexes_contact_right_hand_index_finger_distal_release_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Distal].contact (8 bytes)
    n61_reflexes_contact_right_hand_index_finger_distal_contact_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Distal].contact (8 bytes)
    n61_reflexes_contact_right_hand_index_finger_distal_contact_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Distal].one (0 bytes)
    n62_reflexes_contact_right_hand_index_finger_distal_one_in: [F; 0],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Distal].one (8 bytes)
    n62_reflexes_contact_right_hand_index_finger_distal_one_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Proximal].position (8 bytes)
    n63_reflexes_contact_right_hand_index_finger_proximal_position_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Proximal].position (8 bytes)
    n63_reflexes_contact_right_hand_index_finger_proximal_position_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Proximal].effort (8 bytes)
    n64_reflexes_contact_right_hand_index_finger_proximal_effort_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Proximal].effort (8 bytes)
    n64_reflexes_contact_right_hand_index_finger_proximal_effort_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Proximal].release (8 bytes)
    n65_reflexes_contact_right_hand_index_finger_proximal_release_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Proximal].release (8 bytes)
    n65_reflexes_contact_right_hand_index_finger_proximal_release_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Proximal].contact (8 bytes)
    n66_reflexes_contact_right_hand_index_finger_proximal_contact_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Proximal].contact (8 bytes)
    n66_reflexes_contact_right_hand_index_finger_proximal_contact_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Index_Finger_Proximal].one (0 bytes)
    n67_reflexes_contact_right_hand_index_finger_proximal_one_in: [F; 0],
    /// output of reflexes.contact[Right_Hand_Index_Finger_Proximal].one (8 bytes)
    n67_reflexes_contact_right_hand_index_finger_proximal_one_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].position (8 bytes)
    n68_reflexes_contact_right_hand_middle_finger_proximal_position_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Proximal].position (8 bytes)
    n68_reflexes_contact_right_hand_middle_finger_proximal_position_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].effort (8 bytes)
    n69_reflexes_contact_right_hand_middle_finger_proximal_effort_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Proximal].effort (8 bytes)
    n69_reflexes_contact_right_hand_middle_finger_proximal_effort_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].release (8 bytes)
    n70_reflexes_contact_right_hand_middle_finger_proximal_release_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Proximal].release (8 bytes)
    n70_reflexes_contact_right_hand_middle_finger_proximal_release_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].contact (8 bytes)
    n71_reflexes_contact_right_hand_middle_finger_proximal_contact_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Proximal].contact (8 bytes)
    n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].one (0 bytes)
    n72_reflexes_contact_right_hand_middle_finger_proximal_one_in: [F; 0],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Proximal].one (8 bytes)
    n72_reflexes_contact_right_hand_middle_finger_proximal_one_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Distal].position (8 bytes)
    n73_reflexes_contact_right_hand_middle_finger_distal_position_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Distal].position (8 bytes)
    n73_reflexes_contact_right_hand_middle_finger_distal_position_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Distal].effort (8 bytes)
    n74_reflexes_contact_right_hand_middle_finger_distal_effort_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Distal].effort (8 bytes)
    n74_reflexes_contact_right_hand_middle_finger_distal_effort_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Distal].release (8 bytes)
    n75_reflexes_contact_right_hand_middle_finger_distal_release_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Distal].release (8 bytes)
    n75_reflexes_contact_right_hand_middle_finger_distal_release_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Distal].contact (8 bytes)
    n76_reflexes_contact_right_hand_middle_finger_distal_contact_in: [F; 1],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Distal].contact (8 bytes)
    n76_reflexes_contact_right_hand_middle_finger_distal_contact_out: [F; 1],
    /// input of reflexes.contact[Right_Hand_Middle_Finger_Distal].one (0 bytes)
    n77_reflexes_contact_right_hand_middle_finger_distal_one_in: [F; 0],
    /// output of reflexes.contact[Right_Hand_Middle_Finger_Distal].one (8 bytes)
    n77_reflexes_contact_right_hand_middle_finger_distal_one_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Thumb_Flexion].contact (8 bytes)
    n78_reflexes_gate_right_hand_thumb_flexion_contact_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Thumb_Flexion].contact (8 bytes)
    n78_reflexes_gate_right_hand_thumb_flexion_contact_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Thumb_Flexion].gate (8 bytes)
    n79_reflexes_gate_right_hand_thumb_flexion_gate_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Thumb_Flexion].gate (8 bytes)
    n79_reflexes_gate_right_hand_thumb_flexion_gate_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Thumb_Flexion].tonic (0 bytes)
    n80_reflexes_gate_right_hand_thumb_flexion_tonic_in: [F; 0],
    /// output of reflexes.gate[Right_Hand_Thumb_Flexion].tonic (8 bytes)
    n80_reflexes_gate_right_hand_thumb_flexion_tonic_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].target (8 bytes)
    n81_reflexes_control_right_hand_thumb_flexion_target_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].target (8 bytes)
    n81_reflexes_control_right_hand_thumb_flexion_target_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].effort (8 bytes)
    n82_reflexes_control_right_hand_thumb_flexion_effort_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].effort (8 bytes)
    n82_reflexes_control_right_hand_thumb_flexion_effort_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].inhibit (8 bytes)
    n83_reflexes_control_right_hand_thumb_flexion_inhibit_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].inhibit (8 bytes)
    n83_reflexes_control_right_hand_thumb_flexion_inhibit_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].y (8 bytes)
    n84_reflexes_control_right_hand_thumb_flexion_y_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].y (8 bytes)
    n84_reflexes_control_right_hand_thumb_flexion_y_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.u (8 bytes)
    n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.u (8 bytes)
    n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.reset (8 bytes)
    n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.reset (8 bytes)
    n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.value (8 bytes)
    n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.value (8 bytes)
    n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.u (8 bytes)
    n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.u (8 bytes)
    n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.reset (8 bytes)
    n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.reset (8 bytes)
    n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.value (8 bytes)
    n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.value (8 bytes)
    n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_out: [F; 1],
    /// input of reflexes.target[Right_Hand_Thumb_Flexion] (0 bytes)
    n91_reflexes_target_right_hand_thumb_flexion_in: [F; 0],
    /// output of reflexes.target[Right_Hand_Thumb_Flexion] (8 bytes)
    n91_reflexes_target_right_hand_thumb_flexion_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Index_Finger_Distal].contact (8 bytes)
    n92_reflexes_gate_right_hand_index_finger_distal_contact_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Index_Finger_Distal].contact (8 bytes)
    n92_reflexes_gate_right_hand_index_finger_distal_contact_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Index_Finger_Distal].gate (8 bytes)
    n93_reflexes_gate_right_hand_index_finger_distal_gate_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Index_Finger_Distal].gate (8 bytes)
    n93_reflexes_gate_right_hand_index_finger_distal_gate_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Index_Finger_Distal].tonic (0 bytes)
    n94_reflexes_gate_right_hand_index_finger_distal_tonic_in: [F; 0],
    /// output of reflexes.gate[Right_Hand_Index_Finger_Distal].tonic (8 bytes)
    n94_reflexes_gate_right_hand_index_finger_distal_tonic_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].target (8 bytes)
    n95_reflexes_control_right_hand_index_finger_distal_target_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].target (8 bytes)
    n95_reflexes_control_right_hand_index_finger_distal_target_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].effort (8 bytes)
    n96_reflexes_control_right_hand_index_finger_distal_effort_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].effort (8 bytes)
    n96_reflexes_control_right_hand_index_finger_distal_effort_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].inhibit (8 bytes)
    n97_reflexes_control_right_hand_index_finger_distal_inhibit_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].inhibit (8 bytes)
    n97_reflexes_control_right_hand_index_finger_distal_inhibit_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].y (8 bytes)
    n98_reflexes_control_right_hand_index_finger_distal_y_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].y (8 bytes)
    n98_reflexes_control_right_hand_index_finger_distal_y_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.u (8 bytes)
    n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.u (8 bytes)
    n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.reset (8 bytes)
    n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.reset (8 bytes)
    n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.value (8 bytes)
    n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.value (8 bytes)
    n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.u (8 bytes)
    n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.u (8 bytes)
    n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.reset (8 bytes)
    n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.reset (8 bytes)
    n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.value (8 bytes)
    n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.value (8 bytes)
    n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_out: [F; 1],
    /// input of reflexes.target[Right_Hand_Index_Finger_Distal] (0 bytes)
    n105_reflexes_target_right_hand_index_finger_distal_in: [F; 0],
    /// output of reflexes.target[Right_Hand_Index_Finger_Distal] (8 bytes)
    n105_reflexes_target_right_hand_index_finger_distal_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Index_Finger_Proximal].contact (8 bytes)
    n106_reflexes_gate_right_hand_index_finger_proximal_contact_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Index_Finger_Proximal].contact (8 bytes)
    n106_reflexes_gate_right_hand_index_finger_proximal_contact_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Index_Finger_Proximal].gate (8 bytes)
    n107_reflexes_gate_right_hand_index_finger_proximal_gate_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Index_Finger_Proximal].gate (8 bytes)
    n107_reflexes_gate_right_hand_index_finger_proximal_gate_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Index_Finger_Proximal].tonic (0 bytes)
    n108_reflexes_gate_right_hand_index_finger_proximal_tonic_in: [F; 0],
    /// output of reflexes.gate[Right_Hand_Index_Finger_Proximal].tonic (8 bytes)
    n108_reflexes_gate_right_hand_index_finger_proximal_tonic_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].target (8 bytes)
    n109_reflexes_control_right_hand_index_finger_proximal_target_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].target (8 bytes)
    n109_reflexes_control_right_hand_index_finger_proximal_target_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].effort (8 bytes)
    n110_reflexes_control_right_hand_index_finger_proximal_effort_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].effort (8 bytes)
    n110_reflexes_control_right_hand_index_finger_proximal_effort_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit (8 bytes)
    n111_reflexes_control_right_hand_index_finger_proximal_inhibit_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit (8 bytes)
    n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].y (8 bytes)
    n112_reflexes_control_right_hand_index_finger_proximal_y_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].y (8 bytes)
    n112_reflexes_control_right_hand_index_finger_proximal_y_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.u (8 bytes)
    n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.u (8 bytes)
    n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.reset (8 bytes)
    n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.reset (8 bytes)
    n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.value (8 bytes)
    n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.value (8 bytes)
    n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.u (8 bytes)
    n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.u (8 bytes)
    n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.reset (8 bytes)
    n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.reset (8 bytes)
    n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.value (8 bytes)
    n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.value (8 bytes)
    n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_out: [F; 1],
    /// input of reflexes.target[Right_Hand_Index_Finger_Proximal] (0 bytes)
    n119_reflexes_target_right_hand_index_finger_proximal_in: [F; 0],
    /// output of reflexes.target[Right_Hand_Index_Finger_Proximal] (8 bytes)
    n119_reflexes_target_right_hand_index_finger_proximal_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Middle_Finger_Proximal].contact (8 bytes)
    n120_reflexes_gate_right_hand_middle_finger_proximal_contact_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Middle_Finger_Proximal].contact (8 bytes)
    n120_reflexes_gate_right_hand_middle_finger_proximal_contact_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Middle_Finger_Proximal].gate (8 bytes)
    n121_reflexes_gate_right_hand_middle_finger_proximal_gate_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Middle_Finger_Proximal].gate (8 bytes)
    n121_reflexes_gate_right_hand_middle_finger_proximal_gate_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Middle_Finger_Proximal].tonic (0 bytes)
    n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_in: [F; 0],
    /// output of reflexes.gate[Right_Hand_Middle_Finger_Proximal].tonic (8 bytes)
    n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].target (8 bytes)
    n123_reflexes_control_right_hand_middle_finger_proximal_target_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].target (8 bytes)
    n123_reflexes_control_right_hand_middle_finger_proximal_target_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].effort (8 bytes)
    n124_reflexes_control_right_hand_middle_finger_proximal_effort_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].effort (8 bytes)
    n124_reflexes_control_right_hand_middle_finger_proximal_effort_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit (8 bytes)
    n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit (8 bytes)
    n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].y (8 bytes)
    n126_reflexes_control_right_hand_middle_finger_proximal_y_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].y (8 bytes)
    n126_reflexes_control_right_hand_middle_finger_proximal_y_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.u (8 bytes)
    n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.u (8 bytes)
    n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.reset (8 bytes)
    n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.reset (8 bytes)
    n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.value (8 bytes)
    n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.value (8 bytes)
    n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.u (8 bytes)
    n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.u (8 bytes)
    n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.reset (8 bytes)
    n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.reset (8 bytes)
    n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.value (8 bytes)
    n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.value (8 bytes)
    n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_out: [F; 1],
    /// input of reflexes.target[Right_Hand_Middle_Finger_Proximal] (0 bytes)
    n133_reflexes_target_right_hand_middle_finger_proximal_in: [F; 0],
    /// output of reflexes.target[Right_Hand_Middle_Finger_Proximal] (8 bytes)
    n133_reflexes_target_right_hand_middle_finger_proximal_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Middle_Finger_Distal].contact (8 bytes)
    n134_reflexes_gate_right_hand_middle_finger_distal_contact_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Middle_Finger_Distal].contact (8 bytes)
    n134_reflexes_gate_right_hand_middle_finger_distal_contact_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Middle_Finger_Distal].gate (8 bytes)
    n135_reflexes_gate_right_hand_middle_finger_distal_gate_in: [F; 1],
    /// output of reflexes.gate[Right_Hand_Middle_Finger_Distal].gate (8 bytes)
    n135_reflexes_gate_right_hand_middle_finger_distal_gate_out: [F; 1],
    /// input of reflexes.gate[Right_Hand_Middle_Finger_Distal].tonic (0 bytes)
    n136_reflexes_gate_right_hand_middle_finger_distal_tonic_in: [F; 0],
    /// output of reflexes.gate[Right_Hand_Middle_Finger_Distal].tonic (8 bytes)
    n136_reflexes_gate_right_hand_middle_finger_distal_tonic_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].target (8 bytes)
    n137_reflexes_control_right_hand_middle_finger_distal_target_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].target (8 bytes)
    n137_reflexes_control_right_hand_middle_finger_distal_target_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].effort (8 bytes)
    n138_reflexes_control_right_hand_middle_finger_distal_effort_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].effort (8 bytes)
    n138_reflexes_control_right_hand_middle_finger_distal_effort_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit (8 bytes)
    n139_reflexes_control_right_hand_middle_finger_distal_inhibit_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit (8 bytes)
    n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].y (8 bytes)
    n140_reflexes_control_right_hand_middle_finger_distal_y_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].y (8 bytes)
    n140_reflexes_control_right_hand_middle_finger_distal_y_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.u (8 bytes)
    n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.u (8 bytes)
    n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.reset (8 bytes)
    n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.reset (8 bytes)
    n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.value (8 bytes)
    n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.value (8 bytes)
    n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.u (8 bytes)
    n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.u (8 bytes)
    n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.reset (8 bytes)
    n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.reset (8 bytes)
    n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_out: [F; 1],
    /// input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.value (8 bytes)
    n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_in: [F; 1],
    /// output of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.value (8 bytes)
    n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_out: [F; 1],
    /// input of reflexes.target[Right_Hand_Middle_Finger_Distal] (0 bytes)
    n147_reflexes_target_right_hand_middle_finger_distal_in: [F; 0],
    /// output of reflexes.target[Right_Hand_Middle_Finger_Distal] (8 bytes)
    n147_reflexes_target_right_hand_middle_finger_distal_out: [F; 1],
    /// decoded input of primitives.hand[cylinder].osc.osc (16 bytes)
    e0_primitives_hand_cylinder_osc_osc_in: [F; 2],
    /// voltages of primitives.hand[cylinder].osc.osc (1600 bytes)
    e0_primitives_hand_cylinder_osc_osc_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[cylinder].osc.osc (200 bytes)
    e0_primitives_hand_cylinder_osc_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[cylinder].osc.osc (1600 bytes)
    e0_primitives_hand_cylinder_osc_osc_p: [F; 200],
    /// neurons of primitives.hand[cylinder].osc.osc that spiked this step (816 bytes)
    e0_primitives_hand_cylinder_osc_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.hand[cylinder].state (16 bytes)
    e1_primitives_hand_cylinder_state_in: [F; 2],
    /// voltages of primitives.hand[cylinder].state (1600 bytes)
    e1_primitives_hand_cylinder_state_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[cylinder].state (200 bytes)
    e1_primitives_hand_cylinder_state_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[cylinder].state (1600 bytes)
    e1_primitives_hand_cylinder_state_p: [F; 200],
    /// neurons of primitives.hand[cylinder].state that spiked this step (816 bytes)
    e1_primitives_hand_cylinder_state_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.hand[pinch].osc.osc (16 bytes)
    e2_primitives_hand_pinch_osc_osc_in: [F; 2],
    /// voltages of primitives.hand[pinch].osc.osc (1600 bytes)
    e2_primitives_hand_pinch_osc_osc_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[pinch].osc.osc (200 bytes)
    e2_primitives_hand_pinch_osc_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[pinch].osc.osc (1600 bytes)
    e2_primitives_hand_pinch_osc_osc_p: [F; 200],
    /// neurons of primitives.hand[pinch].osc.osc that spiked this step (816 bytes)
    e2_primitives_hand_pinch_osc_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.hand[pinch].state (16 bytes)
    e3_primitives_hand_pinch_state_in: [F; 2],
    /// voltages of primitives.hand[pinch].state (1600 bytes)
    e3_primitives_hand_pinch_state_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[pinch].state (200 bytes)
    e3_primitives_hand_pinch_state_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[pinch].state (1600 bytes)
    e3_primitives_hand_pinch_state_p: [F; 200],
    /// neurons of primitives.hand[pinch].state that spiked this step (816 bytes)
    e3_primitives_hand_pinch_state_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.hand[sphere].osc.osc (16 bytes)
    e4_primitives_hand_sphere_osc_osc_in: [F; 2],
    /// voltages of primitives.hand[sphere].osc.osc (1600 bytes)
    e4_primitives_hand_sphere_osc_osc_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[sphere].osc.osc (200 bytes)
    e4_primitives_hand_sphere_osc_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[sphere].osc.osc (1600 bytes)
    e4_primitives_hand_sphere_osc_osc_p: [F; 200],
    /// neurons of primitives.hand[sphere].osc.osc that spiked this step (816 bytes)
    e4_primitives_hand_sphere_osc_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.hand[sphere].state (16 bytes)
    e5_primitives_hand_sphere_state_in: [F; 2],
    /// voltages of primitives.hand[sphere].state (1600 bytes)
    e5_primitives_hand_sphere_state_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[sphere].state (200 bytes)
    e5_primitives_hand_sphere_state_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[sphere].state (1600 bytes)
    e5_primitives_hand_sphere_state_p: [F; 200],
    /// neurons of primitives.hand[sphere].state that spiked this step (816 bytes)
    e5_primitives_hand_sphere_state_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.hand[rest].osc.osc (16 bytes)
    e6_primitives_hand_rest_osc_osc_in: [F; 2],
    /// voltages of primitives.hand[rest].osc.osc (1600 bytes)
    e6_primitives_hand_rest_osc_osc_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[rest].osc.osc (200 bytes)
    e6_primitives_hand_rest_osc_osc_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[rest].osc.osc (1600 bytes)
    e6_primitives_hand_rest_osc_osc_p: [F; 200],
    /// neurons of primitives.hand[rest].osc.osc that spiked this step (816 bytes)
    e6_primitives_hand_rest_osc_osc_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.hand[rest].state (16 bytes)
    e7_primitives_hand_rest_state_in: [F; 2],
    /// voltages of primitives.hand[rest].state (1600 bytes)
    e7_primitives_hand_rest_state_v: [F; 200],
    /// steps left of the refractory periods of primitives.hand[rest].state (200 bytes)
    e7_primitives_hand_rest_state_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.hand[rest].state (1600 bytes)
    e7_primitives_hand_rest_state_p: [F; 200],
    /// neurons of primitives.hand[rest].state that spiked this step (816 bytes)
    e7_primitives_hand_rest_state_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[thumb].error (8 bytes)
    e8_primitives_finger_thumb_error_in: [F; 1],
    /// voltages of primitives.finger[thumb].error (1600 bytes)
    e8_primitives_finger_thumb_error_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[thumb].error (200 bytes)
    e8_primitives_finger_thumb_error_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[thumb].error (1600 bytes)
    e8_primitives_finger_thumb_error_p: [F; 200],
    /// neurons of primitives.finger[thumb].error that spiked this step (816 bytes)
    e8_primitives_finger_thumb_error_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[thumb].act (8 bytes)
    e9_primitives_finger_thumb_act_in: [F; 1],
    /// voltages of primitives.finger[thumb].act (1600 bytes)
    e9_primitives_finger_thumb_act_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[thumb].act (200 bytes)
    e9_primitives_finger_thumb_act_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[thumb].act (1600 bytes)
    e9_primitives_finger_thumb_act_p: [F; 200],
    /// neurons of primitives.finger[thumb].act that spiked this step (816 bytes)
    e9_primitives_finger_thumb_act_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[thumb_opposition].error (8 bytes)
    e10_primitives_finger_thumb_opposition_error_in: [F; 1],
    /// voltages of primitives.finger[thumb_opposition].error (1600 bytes)
    e10_primitives_finger_thumb_opposition_error_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[thumb_opposition].error (200 bytes)
    e10_primitives_finger_thumb_opposition_error_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[thumb_opposition].error (1600 bytes)
    e10_primitives_finger_thumb_opposition_error_p: [F; 200],
    /// neurons of primitives.finger[thumb_opposition].error that spiked this step (816 bytes)
    e10_primitives_finger_thumb_opposition_error_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[thumb_opposition].act (8 bytes)
    e11_primitives_finger_thumb_opposition_act_in: [F; 1],
    /// voltages of primitives.finger[thumb_opposition].act (1600 bytes)
    e11_primitives_finger_thumb_opposition_act_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[thumb_opposition].act (200 bytes)
    e11_primitives_finger_thumb_opposition_act_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[thumb_opposition].act (1600 bytes)
    e11_primitives_finger_thumb_opposition_act_p: [F; 200],
    /// neurons of primitives.finger[thumb_opposition].act that spiked this step (816 bytes)
    e11_primitives_finger_thumb_opposition_act_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[index].error (8 bytes)
    e12_primitives_finger_index_error_in: [F; 1],
    /// voltages of primitives.finger[index].error (1600 bytes)
    e12_primitives_finger_index_error_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[index].error (200 bytes)
    e12_primitives_finger_index_error_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[index].error (1600 bytes)
    e12_primitives_finger_index_error_p: [F; 200],
    /// neurons of primitives.finger[index].error that spiked this step (816 bytes)
    e12_primitives_finger_index_error_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[index].act (8 bytes)
    e13_primitives_finger_index_act_in: [F; 1],
    /// voltages of primitives.finger[index].act (1600 bytes)
    e13_primitives_finger_index_act_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[index].act (200 bytes)
    e13_primitives_finger_index_act_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[index].act (1600 bytes)
    e13_primitives_finger_index_act_p: [F; 200],
    /// neurons of primitives.finger[index].act that spiked this step (816 bytes)
    e13_primitives_finger_index_act_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[middle].error (8 bytes)
    e14_primitives_finger_middle_error_in: [F; 1],
    /// voltages of primitives.finger[middle].error (1600 bytes)
    e14_primitives_finger_middle_error_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[middle].error (200 bytes)
    e14_primitives_finger_middle_error_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[middle].error (1600 bytes)
    e14_primitives_finger_middle_error_p: [F; 200],
    /// neurons of primitives.finger[middle].error that spiked this step (816 bytes)
    e14_primitives_finger_middle_error_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[middle].act (8 bytes)
    e15_primitives_finger_middle_act_in: [F; 1],
    /// voltages of primitives.finger[middle].act (1600 bytes)
    e15_primitives_finger_middle_act_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[middle].act (200 bytes)
    e15_primitives_finger_middle_act_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[middle].act (1600 bytes)
    e15_primitives_finger_middle_act_p: [F; 200],
    /// neurons of primitives.finger[middle].act that spiked this step (816 bytes)
    e15_primitives_finger_middle_act_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[ring].error (8 bytes)
    e16_primitives_finger_ring_error_in: [F; 1],
    /// voltages of primitives.finger[ring].error (1600 bytes)
    e16_primitives_finger_ring_error_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[ring].error (200 bytes)
    e16_primitives_finger_ring_error_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[ring].error (1600 bytes)
    e16_primitives_finger_ring_error_p: [F; 200],
    /// neurons of primitives.finger[ring].error that spiked this step (816 bytes)
    e16_primitives_finger_ring_error_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[ring].act (8 bytes)
    e17_primitives_finger_ring_act_in: [F; 1],
    /// voltages of primitives.finger[ring].act (1600 bytes)
    e17_primitives_finger_ring_act_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[ring].act (200 bytes)
    e17_primitives_finger_ring_act_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[ring].act (1600 bytes)
    e17_primitives_finger_ring_act_p: [F; 200],
    /// neurons of primitives.finger[ring].act that spiked this step (816 bytes)
    e17_primitives_finger_ring_act_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[pinky].error (8 bytes)
    e18_primitives_finger_pinky_error_in: [F; 1],
    /// voltages of primitives.finger[pinky].error (1600 bytes)
    e18_primitives_finger_pinky_error_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[pinky].error (200 bytes)
    e18_primitives_finger_pinky_error_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[pinky].error (1600 bytes)
    e18_primitives_finger_pinky_error_p: [F; 200],
    /// neurons of primitives.finger[pinky].error that spiked this step (816 bytes)
    e18_primitives_finger_pinky_error_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[pinky].act (8 bytes)
    e19_primitives_finger_pinky_act_in: [F; 1],
    /// voltages of primitives.finger[pinky].act (1600 bytes)
    e19_primitives_finger_pinky_act_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[pinky].act (200 bytes)
    e19_primitives_finger_pinky_act_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[pinky].act (1600 bytes)
    e19_primitives_finger_pinky_act_p: [F; 200],
    /// neurons of primitives.finger[pinky].act that spiked this step (816 bytes)
    e19_primitives_finger_pinky_act_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[finger_spread].error (8 bytes)
    e20_primitives_finger_finger_spread_error_in: [F; 1],
    /// voltages of primitives.finger[finger_spread].error (1600 bytes)
    e20_primitives_finger_finger_spread_error_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[finger_spread].error (200 bytes)
    e20_primitives_finger_finger_spread_error_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[finger_spread].error (1600 bytes)
    e20_primitives_finger_finger_spread_error_p: [F; 200],
    /// neurons of primitives.finger[finger_spread].error that spiked this step (816 bytes)
    e20_primitives_finger_finger_spread_error_spk: snnc_runtime::Spikes<200>,
    /// decoded input of primitives.finger[finger_spread].act (8 bytes)
    e21_primitives_finger_finger_spread_act_in: [F; 1],
    /// voltages of primitives.finger[finger_spread].act (1600 bytes)
    e21_primitives_finger_finger_spread_act_v: [F; 200],
    /// steps left of the refractory periods of primitives.finger[finger_spread].act (200 bytes)
    e21_primitives_finger_finger_spread_act_r: [u8; 200],
    /// factors of the steps that end the refractory periods of primitives.finger[finger_spread].act (1600 bytes)
    e21_primitives_finger_finger_spread_act_p: [F; 200],
    /// neurons of primitives.finger[finger_spread].act that spiked this step (816 bytes)
    e21_primitives_finger_finger_spread_act_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.opening (8 bytes)
    e22_reflexes_opening_in: [F; 1],
    /// voltages of reflexes.opening (2800 bytes)
    e22_reflexes_opening_v: [F; 350],
    /// steps left of the refractory periods of reflexes.opening (350 bytes)
    e22_reflexes_opening_r: [u8; 350],
    /// factors of the steps that end the refractory periods of reflexes.opening (2800 bytes)
    e22_reflexes_opening_p: [F; 350],
    /// neurons of reflexes.opening that spiked this step (1416 bytes)
    e22_reflexes_opening_spk: snnc_runtime::Spikes<350>,
    /// decoded input of reflexes.contact[Right_Hand_Thumb_Flexion].motion (16 bytes)
    e23_reflexes_contact_right_hand_thumb_flexion_motion_in: [F; 2],
    /// voltages of reflexes.contact[Right_Hand_Thumb_Flexion].motion (3200 bytes)
    e23_reflexes_contact_right_hand_thumb_flexion_motion_v: [F; 400],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Thumb_Flexion].motion (400 bytes)
    e23_reflexes_contact_right_hand_thumb_flexion_motion_r: [u8; 400],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Thumb_Flexion].motion (3200 bytes)
    e23_reflexes_contact_right_hand_thumb_flexion_motion_p: [F; 400],
    /// neurons of reflexes.contact[Right_Hand_Thumb_Flexion].motion that spiked this step (1616 bytes)
    e23_reflexes_contact_right_hand_thumb_flexion_motion_spk: snnc_runtime::Spikes<400>,
    /// decoded input of reflexes.contact[Right_Hand_Thumb_Flexion].inter (8 bytes)
    e24_reflexes_contact_right_hand_thumb_flexion_inter_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Thumb_Flexion].inter (1600 bytes)
    e24_reflexes_contact_right_hand_thumb_flexion_inter_v: [F; 200],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Thumb_Flexion].inter (200 bytes)
    e24_reflexes_contact_right_hand_thumb_flexion_inter_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Thumb_Flexion].inter (1600 bytes)
    e24_reflexes_contact_right_hand_thumb_flexion_inter_p: [F; 200],
    /// neurons of reflexes.contact[Right_Hand_Thumb_Flexion].inter that spiked this step (816 bytes)
    e24_reflexes_contact_right_hand_thumb_flexion_inter_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.contact[Right_Hand_Thumb_Flexion].speed (8 bytes)
    e25_reflexes_contact_right_hand_thumb_flexion_speed_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Thumb_Flexion].speed (800 bytes)
    e25_reflexes_contact_right_hand_thumb_flexion_speed_v: [F; 100],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Thumb_Flexion].speed (100 bytes)
    e25_reflexes_contact_right_hand_thumb_flexion_speed_r: [u8; 100],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Thumb_Flexion].speed (800 bytes)
    e25_reflexes_contact_right_hand_thumb_flexion_speed_p: [F; 100],
    /// neurons of reflexes.contact[Right_Hand_Thumb_Flexion].speed that spiked this step (416 bytes)
    e25_reflexes_contact_right_hand_thumb_flexion_speed_spk: snnc_runtime::Spikes<100>,
    /// decoded input of reflexes.contact[Right_Hand_Index_Finger_Distal].motion (16 bytes)
    e26_reflexes_contact_right_hand_index_finger_distal_motion_in: [F; 2],
    /// voltages of reflexes.contact[Right_Hand_Index_Finger_Distal].motion (3200 bytes)
    e26_reflexes_contact_right_hand_index_finger_distal_motion_v: [F; 400],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Distal].motion (400 bytes)
    e26_reflexes_contact_right_hand_index_finger_distal_motion_r: [u8; 400],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Distal].motion (3200 bytes)
    e26_reflexes_contact_right_hand_index_finger_distal_motion_p: [F; 400],
    /// neurons of reflexes.contact[Right_Hand_Index_Finger_Distal].motion that spiked this step (1616 bytes)
    e26_reflexes_contact_right_hand_index_finger_distal_motion_spk: snnc_runtime::Spikes<
        400,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Index_Finger_Distal].inter (8 bytes)
    e27_reflexes_contact_right_hand_index_finger_distal_inter_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Index_Finger_Distal].inter (1600 bytes)
    e27_reflexes_contact_right_hand_index_finger_distal_inter_v: [F; 200],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Distal].inter (200 bytes)
    e27_reflexes_contact_right_hand_index_finger_distal_inter_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Distal].inter (1600 bytes)
    e27_reflexes_contact_right_hand_index_finger_distal_inter_p: [F; 200],
    /// neurons of reflexes.contact[Right_Hand_Index_Finger_Distal].inter that spiked this step (816 bytes)
    e27_reflexes_contact_right_hand_index_finger_distal_inter_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Index_Finger_Distal].speed (8 bytes)
    e28_reflexes_contact_right_hand_index_finger_distal_speed_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Index_Finger_Distal].speed (800 bytes)
    e28_reflexes_contact_right_hand_index_finger_distal_speed_v: [F; 100],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Distal].speed (100 bytes)
    e28_reflexes_contact_right_hand_index_finger_distal_speed_r: [u8; 100],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Distal].speed (800 bytes)
    e28_reflexes_contact_right_hand_index_finger_distal_speed_p: [F; 100],
    /// neurons of reflexes.contact[Right_Hand_Index_Finger_Distal].speed that spiked this step (416 bytes)
    e28_reflexes_contact_right_hand_index_finger_distal_speed_spk: snnc_runtime::Spikes<
        100,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Index_Finger_Proximal].motion (16 bytes)
    e29_reflexes_contact_right_hand_index_finger_proximal_motion_in: [F; 2],
    /// voltages of reflexes.contact[Right_Hand_Index_Finger_Proximal].motion (3200 bytes)
    e29_reflexes_contact_right_hand_index_finger_proximal_motion_v: [F; 400],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Proximal].motion (400 bytes)
    e29_reflexes_contact_right_hand_index_finger_proximal_motion_r: [u8; 400],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Proximal].motion (3200 bytes)
    e29_reflexes_contact_right_hand_index_finger_proximal_motion_p: [F; 400],
    /// neurons of reflexes.contact[Right_Hand_Index_Finger_Proximal].motion that spiked this step (1616 bytes)
    e29_reflexes_contact_right_hand_index_finger_proximal_motion_spk: snnc_runtime::Spikes<
        400,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Index_Finger_Proximal].inter (8 bytes)
    e30_reflexes_contact_right_hand_index_finger_proximal_inter_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Index_Finger_Proximal].inter (1600 bytes)
    e30_reflexes_contact_right_hand_index_finger_proximal_inter_v: [F; 200],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Proximal].inter (200 bytes)
    e30_reflexes_contact_right_hand_index_finger_proximal_inter_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Proximal].inter (1600 bytes)
    e30_reflexes_contact_right_hand_index_finger_proximal_inter_p: [F; 200],
    /// neurons of reflexes.contact[Right_Hand_Index_Finger_Proximal].inter that spiked this step (816 bytes)
    e30_reflexes_contact_right_hand_index_finger_proximal_inter_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Index_Finger_Proximal].speed (8 bytes)
    e31_reflexes_contact_right_hand_index_finger_proximal_speed_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Index_Finger_Proximal].speed (800 bytes)
    e31_reflexes_contact_right_hand_index_finger_proximal_speed_v: [F; 100],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Proximal].speed (100 bytes)
    e31_reflexes_contact_right_hand_index_finger_proximal_speed_r: [u8; 100],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Index_Finger_Proximal].speed (800 bytes)
    e31_reflexes_contact_right_hand_index_finger_proximal_speed_p: [F; 100],
    /// neurons of reflexes.contact[Right_Hand_Index_Finger_Proximal].speed that spiked this step (416 bytes)
    e31_reflexes_contact_right_hand_index_finger_proximal_speed_spk: snnc_runtime::Spikes<
        100,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion (16 bytes)
    e32_reflexes_contact_right_hand_middle_finger_proximal_motion_in: [F; 2],
    /// voltages of reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion (3200 bytes)
    e32_reflexes_contact_right_hand_middle_finger_proximal_motion_v: [F; 400],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion (400 bytes)
    e32_reflexes_contact_right_hand_middle_finger_proximal_motion_r: [u8; 400],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion (3200 bytes)
    e32_reflexes_contact_right_hand_middle_finger_proximal_motion_p: [F; 400],
    /// neurons of reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion that spiked this step (1616 bytes)
    e32_reflexes_contact_right_hand_middle_finger_proximal_motion_spk: snnc_runtime::Spikes<
        400,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter (8 bytes)
    e33_reflexes_contact_right_hand_middle_finger_proximal_inter_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter (1600 bytes)
    e33_reflexes_contact_right_hand_middle_finger_proximal_inter_v: [F; 200],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter (200 bytes)
    e33_reflexes_contact_right_hand_middle_finger_proximal_inter_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter (1600 bytes)
    e33_reflexes_contact_right_hand_middle_finger_proximal_inter_p: [F; 200],
    /// neurons of reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter that spiked this step (816 bytes)
    e33_reflexes_contact_right_hand_middle_finger_proximal_inter_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed (8 bytes)
    e34_reflexes_contact_right_hand_middle_finger_proximal_speed_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed (800 bytes)
    e34_reflexes_contact_right_hand_middle_finger_proximal_speed_v: [F; 100],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed (100 bytes)
    e34_reflexes_contact_right_hand_middle_finger_proximal_speed_r: [u8; 100],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed (800 bytes)
    e34_reflexes_contact_right_hand_middle_finger_proximal_speed_p: [F; 100],
    /// neurons of reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed that spiked this step (416 bytes)
    e34_reflexes_contact_right_hand_middle_finger_proximal_speed_spk: snnc_runtime::Spikes<
        100,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Middle_Finger_Distal].motion (16 bytes)
    e35_reflexes_contact_right_hand_middle_finger_distal_motion_in: [F; 2],
    /// voltages of reflexes.contact[Right_Hand_Middle_Finger_Distal].motion (3200 bytes)
    e35_reflexes_contact_right_hand_middle_finger_distal_motion_v: [F; 400],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Distal].motion (400 bytes)
    e35_reflexes_contact_right_hand_middle_finger_distal_motion_r: [u8; 400],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Distal].motion (3200 bytes)
    e35_reflexes_contact_right_hand_middle_finger_distal_motion_p: [F; 400],
    /// neurons of reflexes.contact[Right_Hand_Middle_Finger_Distal].motion that spiked this step (1616 bytes)
    e35_reflexes_contact_right_hand_middle_finger_distal_motion_spk: snnc_runtime::Spikes<
        400,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Middle_Finger_Distal].inter (8 bytes)
    e36_reflexes_contact_right_hand_middle_finger_distal_inter_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Middle_Finger_Distal].inter (1600 bytes)
    e36_reflexes_contact_right_hand_middle_finger_distal_inter_v: [F; 200],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Distal].inter (200 bytes)
    e36_reflexes_contact_right_hand_middle_finger_distal_inter_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Distal].inter (1600 bytes)
    e36_reflexes_contact_right_hand_middle_finger_distal_inter_p: [F; 200],
    /// neurons of reflexes.contact[Right_Hand_Middle_Finger_Distal].inter that spiked this step (816 bytes)
    e36_reflexes_contact_right_hand_middle_finger_distal_inter_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.contact[Right_Hand_Middle_Finger_Distal].speed (8 bytes)
    e37_reflexes_contact_right_hand_middle_finger_distal_speed_in: [F; 1],
    /// voltages of reflexes.contact[Right_Hand_Middle_Finger_Distal].speed (800 bytes)
    e37_reflexes_contact_right_hand_middle_finger_distal_speed_v: [F; 100],
    /// steps left of the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Distal].speed (100 bytes)
    e37_reflexes_contact_right_hand_middle_finger_distal_speed_r: [u8; 100],
    /// factors of the steps that end the refractory periods of reflexes.contact[Right_Hand_Middle_Finger_Distal].speed (800 bytes)
    e37_reflexes_contact_right_hand_middle_finger_distal_speed_p: [F; 100],
    /// neurons of reflexes.contact[Right_Hand_Middle_Finger_Distal].speed that spiked this step (416 bytes)
    e37_reflexes_contact_right_hand_middle_finger_distal_speed_spk: snnc_runtime::Spikes<
        100,
    >,
    /// decoded input of reflexes.gate[Right_Hand_Thumb_Flexion].inhib (8 bytes)
    e38_reflexes_gate_right_hand_thumb_flexion_inhib_in: [F; 1],
    /// voltages of reflexes.gate[Right_Hand_Thumb_Flexion].inhib (1600 bytes)
    e38_reflexes_gate_right_hand_thumb_flexion_inhib_v: [F; 200],
    /// steps left of the refractory periods of reflexes.gate[Right_Hand_Thumb_Flexion].inhib (200 bytes)
    e38_reflexes_gate_right_hand_thumb_flexion_inhib_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.gate[Right_Hand_Thumb_Flexion].inhib (1600 bytes)
    e38_reflexes_gate_right_hand_thumb_flexion_inhib_p: [F; 200],
    /// neurons of reflexes.gate[Right_Hand_Thumb_Flexion].inhib that spiked this step (816 bytes)
    e38_reflexes_gate_right_hand_thumb_flexion_inhib_spk: snnc_runtime::Spikes<200>,
    /// decoded input of reflexes.control[Right_Hand_Thumb_Flexion].error (8 bytes)
    e39_reflexes_control_right_hand_thumb_flexion_error_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Thumb_Flexion].error (4000 bytes)
    e39_reflexes_control_right_hand_thumb_flexion_error_v: [F; 500],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].error (500 bytes)
    e39_reflexes_control_right_hand_thumb_flexion_error_r: [u8; 500],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].error (4000 bytes)
    e39_reflexes_control_right_hand_thumb_flexion_error_p: [F; 500],
    /// neurons of reflexes.control[Right_Hand_Thumb_Flexion].error that spiked this step (2016 bytes)
    e39_reflexes_control_right_hand_thumb_flexion_error_spk: snnc_runtime::Spikes<500>,
    /// decoded input of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state (8 bytes)
    e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state (8000 bytes)
    e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_v: [F; 1000],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state (1000 bytes)
    e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_r: [u8; 1000],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state (8000 bytes)
    e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_p: [F; 1000],
    /// neurons of reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state that spiked this step (4016 bytes)
    e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_spk: snnc_runtime::Spikes<
        1000,
    >,
    /// decoded input of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state (8 bytes)
    e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state (9600 bytes)
    e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_v: [F; 1200],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state (1200 bytes)
    e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_r: [u8; 1200],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state (9600 bytes)
    e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_p: [F; 1200],
    /// neurons of reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state that spiked this step (4816 bytes)
    e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_spk: snnc_runtime::Spikes<
        1200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Thumb_Flexion].out (8 bytes)
    e42_reflexes_control_right_hand_thumb_flexion_out_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Thumb_Flexion].out (3760 bytes)
    e42_reflexes_control_right_hand_thumb_flexion_out_v: [F; 470],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].out (470 bytes)
    e42_reflexes_control_right_hand_thumb_flexion_out_r: [u8; 470],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Thumb_Flexion].out (3760 bytes)
    e42_reflexes_control_right_hand_thumb_flexion_out_p: [F; 470],
    /// neurons of reflexes.control[Right_Hand_Thumb_Flexion].out that spiked this step (1896 bytes)
    e42_reflexes_control_right_hand_thumb_flexion_out_spk: snnc_runtime::Spikes<470>,
    /// decoded input of reflexes.gate[Right_Hand_Index_Finger_Distal].inhib (8 bytes)
    e43_reflexes_gate_right_hand_index_finger_distal_inhib_in: [F; 1],
    /// voltages of reflexes.gate[Right_Hand_Index_Finger_Distal].inhib (1600 bytes)
    e43_reflexes_gate_right_hand_index_finger_distal_inhib_v: [F; 200],
    /// steps left of the refractory periods of reflexes.gate[Right_Hand_Index_Finger_Distal].inhib (200 bytes)
    e43_reflexes_gate_right_hand_index_finger_distal_inhib_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.gate[Right_Hand_Index_Finger_Distal].inhib (1600 bytes)
    e43_reflexes_gate_right_hand_index_finger_distal_inhib_p: [F; 200],
    /// neurons of reflexes.gate[Right_Hand_Index_Finger_Distal].inhib that spiked this step (816 bytes)
    e43_reflexes_gate_right_hand_index_finger_distal_inhib_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Distal].error (8 bytes)
    e44_reflexes_control_right_hand_index_finger_distal_error_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Distal].error (4000 bytes)
    e44_reflexes_control_right_hand_index_finger_distal_error_v: [F; 500],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].error (500 bytes)
    e44_reflexes_control_right_hand_index_finger_distal_error_r: [u8; 500],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].error (4000 bytes)
    e44_reflexes_control_right_hand_index_finger_distal_error_p: [F; 500],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Distal].error that spiked this step (2016 bytes)
    e44_reflexes_control_right_hand_index_finger_distal_error_spk: snnc_runtime::Spikes<
        500,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state (8 bytes)
    e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state (8000 bytes)
    e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_v: [F; 1000],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state (1000 bytes)
    e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_r: [u8; 1000],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state (8000 bytes)
    e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_p: [F; 1000],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state that spiked this step (4016 bytes)
    e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_spk: snnc_runtime::Spikes<
        1000,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state (8 bytes)
    e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state (9600 bytes)
    e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_v: [F; 1200],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state (1200 bytes)
    e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_r: [u8; 1200],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state (9600 bytes)
    e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_p: [F; 1200],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state that spiked this step (4816 bytes)
    e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_spk: snnc_runtime::Spikes<
        1200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Distal].out (8 bytes)
    e47_reflexes_control_right_hand_index_finger_distal_out_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Distal].out (3760 bytes)
    e47_reflexes_control_right_hand_index_finger_distal_out_v: [F; 470],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].out (470 bytes)
    e47_reflexes_control_right_hand_index_finger_distal_out_r: [u8; 470],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Distal].out (3760 bytes)
    e47_reflexes_control_right_hand_index_finger_distal_out_p: [F; 470],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Distal].out that spiked this step (1896 bytes)
    e47_reflexes_control_right_hand_index_finger_distal_out_spk: snnc_runtime::Spikes<
        470,
    >,
    /// decoded input of reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib (8 bytes)
    e48_reflexes_gate_right_hand_index_finger_proximal_inhib_in: [F; 1],
    /// voltages of reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib (1600 bytes)
    e48_reflexes_gate_right_hand_index_finger_proximal_inhib_v: [F; 200],
    /// steps left of the refractory periods of reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib (200 bytes)
    e48_reflexes_gate_right_hand_index_finger_proximal_inhib_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib (1600 bytes)
    e48_reflexes_gate_right_hand_index_finger_proximal_inhib_p: [F; 200],
    /// neurons of reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib that spiked this step (816 bytes)
    e48_reflexes_gate_right_hand_index_finger_proximal_inhib_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Proximal].error (8 bytes)
    e49_reflexes_control_right_hand_index_finger_proximal_error_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Proximal].error (4000 bytes)
    e49_reflexes_control_right_hand_index_finger_proximal_error_v: [F; 500],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].error (500 bytes)
    e49_reflexes_control_right_hand_index_finger_proximal_error_r: [u8; 500],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].error (4000 bytes)
    e49_reflexes_control_right_hand_index_finger_proximal_error_p: [F; 500],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Proximal].error that spiked this step (2016 bytes)
    e49_reflexes_control_right_hand_index_finger_proximal_error_spk: snnc_runtime::Spikes<
        500,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state (8 bytes)
    e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state (8000 bytes)
    e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_v: [F; 1000],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state (1000 bytes)
    e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_r: [u8; 1000],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state (8000 bytes)
    e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_p: [F; 1000],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state that spiked this step (4016 bytes)
    e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_spk: snnc_runtime::Spikes<
        1000,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state (8 bytes)
    e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state (9600 bytes)
    e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_v: [F; 1200],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state (1200 bytes)
    e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_r: [u8; 1200],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state (9600 bytes)
    e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_p: [F; 1200],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state that spiked this step (4816 bytes)
    e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_spk: snnc_runtime::Spikes<
        1200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Index_Finger_Proximal].out (8 bytes)
    e52_reflexes_control_right_hand_index_finger_proximal_out_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Index_Finger_Proximal].out (3760 bytes)
    e52_reflexes_control_right_hand_index_finger_proximal_out_v: [F; 470],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].out (470 bytes)
    e52_reflexes_control_right_hand_index_finger_proximal_out_r: [u8; 470],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Index_Finger_Proximal].out (3760 bytes)
    e52_reflexes_control_right_hand_index_finger_proximal_out_p: [F; 470],
    /// neurons of reflexes.control[Right_Hand_Index_Finger_Proximal].out that spiked this step (1896 bytes)
    e52_reflexes_control_right_hand_index_finger_proximal_out_spk: snnc_runtime::Spikes<
        470,
    >,
    /// decoded input of reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib (8 bytes)
    e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_in: [F; 1],
    /// voltages of reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib (1600 bytes)
    e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_v: [F; 200],
    /// steps left of the refractory periods of reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib (200 bytes)
    e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib (1600 bytes)
    e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_p: [F; 200],
    /// neurons of reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib that spiked this step (816 bytes)
    e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Proximal].error (8 bytes)
    e54_reflexes_control_right_hand_middle_finger_proximal_error_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Proximal].error (4000 bytes)
    e54_reflexes_control_right_hand_middle_finger_proximal_error_v: [F; 500],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].error (500 bytes)
    e54_reflexes_control_right_hand_middle_finger_proximal_error_r: [u8; 500],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].error (4000 bytes)
    e54_reflexes_control_right_hand_middle_finger_proximal_error_p: [F; 500],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Proximal].error that spiked this step (2016 bytes)
    e54_reflexes_control_right_hand_middle_finger_proximal_error_spk: snnc_runtime::Spikes<
        500,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state (8 bytes)
    e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state (8000 bytes)
    e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_v: [F; 1000],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state (1000 bytes)
    e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_r: [u8; 1000],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state (8000 bytes)
    e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_p: [F; 1000],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state that spiked this step (4016 bytes)
    e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_spk: snnc_runtime::Spikes<
        1000,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state (8 bytes)
    e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state (9600 bytes)
    e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_v: [F; 1200],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state (1200 bytes)
    e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_r: [u8; 1200],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state (9600 bytes)
    e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_p: [F; 1200],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state that spiked this step (4816 bytes)
    e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_spk: snnc_runtime::Spikes<
        1200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Proximal].out (8 bytes)
    e57_reflexes_control_right_hand_middle_finger_proximal_out_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Proximal].out (3760 bytes)
    e57_reflexes_control_right_hand_middle_finger_proximal_out_v: [F; 470],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].out (470 bytes)
    e57_reflexes_control_right_hand_middle_finger_proximal_out_r: [u8; 470],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Proximal].out (3760 bytes)
    e57_reflexes_control_right_hand_middle_finger_proximal_out_p: [F; 470],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Proximal].out that spiked this step (1896 bytes)
    e57_reflexes_control_right_hand_middle_finger_proximal_out_spk: snnc_runtime::Spikes<
        470,
    >,
    /// decoded input of reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib (8 bytes)
    e58_reflexes_gate_right_hand_middle_finger_distal_inhib_in: [F; 1],
    /// voltages of reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib (1600 bytes)
    e58_reflexes_gate_right_hand_middle_finger_distal_inhib_v: [F; 200],
    /// steps left of the refractory periods of reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib (200 bytes)
    e58_reflexes_gate_right_hand_middle_finger_distal_inhib_r: [u8; 200],
    /// factors of the steps that end the refractory periods of reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib (1600 bytes)
    e58_reflexes_gate_right_hand_middle_finger_distal_inhib_p: [F; 200],
    /// neurons of reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib that spiked this step (816 bytes)
    e58_reflexes_gate_right_hand_middle_finger_distal_inhib_spk: snnc_runtime::Spikes<
        200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Distal].error (8 bytes)
    e59_reflexes_control_right_hand_middle_finger_distal_error_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Distal].error (4000 bytes)
    e59_reflexes_control_right_hand_middle_finger_distal_error_v: [F; 500],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].error (500 bytes)
    e59_reflexes_control_right_hand_middle_finger_distal_error_r: [u8; 500],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].error (4000 bytes)
    e59_reflexes_control_right_hand_middle_finger_distal_error_p: [F; 500],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Distal].error that spiked this step (2016 bytes)
    e59_reflexes_control_right_hand_middle_finger_distal_error_spk: snnc_runtime::Spikes<
        500,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state (8 bytes)
    e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state (8000 bytes)
    e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_v: [F; 1000],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state (1000 bytes)
    e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_r: [u8; 1000],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state (8000 bytes)
    e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_p: [F; 1000],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state that spiked this step (4016 bytes)
    e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_spk: snnc_runtime::Spikes<
        1000,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state (8 bytes)
    e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state (9600 bytes)
    e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_v: [F; 1200],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state (1200 bytes)
    e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_r: [u8; 1200],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state (9600 bytes)
    e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_p: [F; 1200],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state that spiked this step (4816 bytes)
    e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_spk: snnc_runtime::Spikes<
        1200,
    >,
    /// decoded input of reflexes.control[Right_Hand_Middle_Finger_Distal].out (8 bytes)
    e62_reflexes_control_right_hand_middle_finger_distal_out_in: [F; 1],
    /// voltages of reflexes.control[Right_Hand_Middle_Finger_Distal].out (3760 bytes)
    e62_reflexes_control_right_hand_middle_finger_distal_out_v: [F; 470],
    /// steps left of the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].out (470 bytes)
    e62_reflexes_control_right_hand_middle_finger_distal_out_r: [u8; 470],
    /// factors of the steps that end the refractory periods of reflexes.control[Right_Hand_Middle_Finger_Distal].out (3760 bytes)
    e62_reflexes_control_right_hand_middle_finger_distal_out_p: [F; 470],
    /// neurons of reflexes.control[Right_Hand_Middle_Finger_Distal].out that spiked this step (1896 bytes)
    e62_reflexes_control_right_hand_middle_finger_distal_out_spk: snnc_runtime::Spikes<
        470,
    >,
    /// value of probe `contact[Right_Hand_Thumb_Flexion]` this step (8 bytes)
    probe0_contact_right_hand_thumb_flexion: [F; 1],
    /// synapse of probe `contact[Right_Hand_Thumb_Flexion]` (8 bytes)
    probe0_x: [F; 1],
    /// value of probe `correction_y[Right_Hand_Thumb_Flexion]` this step (8 bytes)
    probe1_correction_y_right_hand_thumb_flexion: [F; 1],
    /// synapse of probe `correction_y[Right_Hand_Thumb_Flexion]` (8 bytes)
    probe1_x: [F; 1],
    /// value of probe `contact[Right_Hand_Index_Finger_Distal]` this step (8 bytes)
    probe2_contact_right_hand_index_finger_distal: [F; 1],
    /// synapse of probe `contact[Right_Hand_Index_Finger_Distal]` (8 bytes)
    probe2_x: [F; 1],
    /// value of probe `correction_y[Right_Hand_Index_Finger_Distal]` this step (8 bytes)
    probe3_correction_y_right_hand_index_finger_distal: [F; 1],
    /// synapse of probe `correction_y[Right_Hand_Index_Finger_Distal]` (8 bytes)
    probe3_x: [F; 1],
    /// value of probe `contact[Right_Hand_Index_Finger_Proximal]` this step (8 bytes)
    probe4_contact_right_hand_index_finger_proximal: [F; 1],
    /// synapse of probe `contact[Right_Hand_Index_Finger_Proximal]` (8 bytes)
    probe4_x: [F; 1],
    /// value of probe `correction_y[Right_Hand_Index_Finger_Proximal]` this step (8 bytes)
    probe5_correction_y_right_hand_index_finger_proximal: [F; 1],
    /// synapse of probe `correction_y[Right_Hand_Index_Finger_Proximal]` (8 bytes)
    probe5_x: [F; 1],
    /// value of probe `contact[Right_Hand_Middle_Finger_Proximal]` this step (8 bytes)
    probe6_contact_right_hand_middle_finger_proximal: [F; 1],
    /// synapse of probe `contact[Right_Hand_Middle_Finger_Proximal]` (8 bytes)
    probe6_x: [F; 1],
    /// value of probe `correction_y[Right_Hand_Middle_Finger_Proximal]` this step (8 bytes)
    probe7_correction_y_right_hand_middle_finger_proximal: [F; 1],
    /// synapse of probe `correction_y[Right_Hand_Middle_Finger_Proximal]` (8 bytes)
    probe7_x: [F; 1],
    /// value of probe `contact[Right_Hand_Middle_Finger_Distal]` this step (8 bytes)
    probe8_contact_right_hand_middle_finger_distal: [F; 1],
    /// synapse of probe `contact[Right_Hand_Middle_Finger_Distal]` (8 bytes)
    probe8_x: [F; 1],
    /// value of probe `correction_y[Right_Hand_Middle_Finger_Distal]` this step (8 bytes)
    probe9_correction_y_right_hand_middle_finger_distal: [F; 1],
    /// synapse of probe `correction_y[Right_Hand_Middle_Finger_Distal]` (8 bytes)
    probe9_x: [F; 1],
    /// value of probe `activation` this step (32 bytes)
    probe10_activation: [F; 4],
    /// value of probe `commands` this step (72 bytes)
    probe11_commands: [F; 9],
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
            c143_reflexes_contact_right_hand_thumb_flexion_motion_reflexes_contact_right_hand_thumb_flexion_motion_line: snnc_runtime::synapse::Delay::new(),
            c155_reflexes_contact_right_hand_index_finger_distal_motion_reflexes_contact_right_hand_index_finger_distal_motion_line: snnc_runtime::synapse::Delay::new(),
            c167_reflexes_contact_right_hand_index_finger_proximal_motion_reflexes_contact_right_hand_index_finger_proximal_motion_line: snnc_runtime::synapse::Delay::new(),
            c179_reflexes_contact_right_hand_middle_finger_proximal_motion_reflexes_contact_right_hand_middle_finger_proximal_motion_line: snnc_runtime::synapse::Delay::new(),
            c191_reflexes_contact_right_hand_middle_finger_distal_motion_reflexes_contact_right_hand_middle_finger_distal_motion_line: snnc_runtime::synapse::Delay::new(),
            lp0_u: [0.0; 38],
            lp0_x: [0.0; 38],
            lp1_u: [0.0; 4],
            lp1_x: [0.0; 4],
            lp2_u: [0.0; 14],
            lp2_x: [0.0; 14],
            lp3_u: [0.0; 291],
            lp3_x: [0.0; 291],
            lp4_u: [0.0; 14],
            lp4_x: [0.0; 14],
            lp5_u: [0.0; 5],
            lp5_x: [0.0; 5],
            lp6_u: [0.0; 10],
            lp6_x: [0.0; 10],
            e0_primitives_hand_cylinder_osc_osc_acc: [0.0; 7],
            e1_primitives_hand_cylinder_state_acc: [0.0; 7],
            e2_primitives_hand_pinch_osc_osc_acc: [0.0; 7],
            e3_primitives_hand_pinch_state_acc: [0.0; 7],
            e4_primitives_hand_sphere_osc_osc_acc: [0.0; 7],
            e5_primitives_hand_sphere_state_acc: [0.0; 7],
            e6_primitives_hand_rest_osc_osc_acc: [0.0; 7],
            e7_primitives_hand_rest_state_acc: [0.0; 7],
            e8_primitives_finger_thumb_error_acc: [0.0; 1],
            e9_primitives_finger_thumb_act_acc: [0.0; 3],
            e10_primitives_finger_thumb_opposition_error_acc: [0.0; 1],
            e11_primitives_finger_thumb_opposition_act_acc: [0.0; 3],
            e12_primitives_finger_index_error_acc: [0.0; 1],
            e13_primitives_finger_index_act_acc: [0.0; 4],
            e14_primitives_finger_middle_error_acc: [0.0; 1],
            e15_primitives_finger_middle_act_acc: [0.0; 4],
            e16_primitives_finger_ring_error_acc: [0.0; 1],
            e17_primitives_finger_ring_act_acc: [0.0; 3],
            e18_primitives_finger_pinky_error_acc: [0.0; 1],
            e19_primitives_finger_pinky_act_acc: [0.0; 3],
            e20_primitives_finger_finger_spread_error_acc: [0.0; 1],
            e21_primitives_finger_finger_spread_act_acc: [0.0; 3],
            e22_reflexes_opening_acc: [0.0; 12],
            e23_reflexes_contact_right_hand_thumb_flexion_motion_acc: [0.0; 3],
            e24_reflexes_contact_right_hand_thumb_flexion_inter_acc: [0.0; 1],
            e25_reflexes_contact_right_hand_thumb_flexion_speed_acc: [0.0; 1],
            e26_reflexes_contact_right_hand_index_finger_distal_motion_acc: [0.0; 3],
            e27_reflexes_contact_right_hand_index_finger_distal_inter_acc: [0.0; 1],
            e28_reflexes_contact_right_hand_index_finger_distal_speed_acc: [0.0; 1],
            e29_reflexes_contact_right_hand_index_finger_proximal_motion_acc: [0.0; 3],
            e30_reflexes_contact_right_hand_index_finger_proximal_inter_acc: [0.0; 1],
            e31_reflexes_contact_right_hand_index_finger_proximal_speed_acc: [0.0; 1],
            e32_reflexes_contact_right_hand_middle_finger_proximal_motion_acc: [0.0; 3],
            e33_reflexes_contact_right_hand_middle_finger_proximal_inter_acc: [0.0; 1],
            e34_reflexes_contact_right_hand_middle_finger_proximal_speed_acc: [0.0; 1],
            e35_reflexes_contact_right_hand_middle_finger_distal_motion_acc: [0.0; 3],
            e36_reflexes_contact_right_hand_middle_finger_distal_inter_acc: [0.0; 1],
            e37_reflexes_contact_right_hand_middle_finger_distal_speed_acc: [0.0; 1],
            e38_reflexes_gate_right_hand_thumb_flexion_inhib_acc: [0.0; 1],
            e39_reflexes_control_right_hand_thumb_flexion_error_acc: [0.0; 3],
            e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_acc: [0.0; 2],
            e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_acc: [0.0; 2],
            e42_reflexes_control_right_hand_thumb_flexion_out_acc: [0.0; 1],
            e43_reflexes_gate_right_hand_index_finger_distal_inhib_acc: [0.0; 1],
            e44_reflexes_control_right_hand_index_finger_distal_error_acc: [0.0; 3],
            e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_acc: [0.0; 2],
            e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_acc: [0.0; 2],
            e47_reflexes_control_right_hand_index_finger_distal_out_acc: [0.0; 1],
            e48_reflexes_gate_right_hand_index_finger_proximal_inhib_acc: [0.0; 1],
            e49_reflexes_control_right_hand_index_finger_proximal_error_acc: [0.0; 3],
            e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_acc: [0.0; 2],
            e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_acc: [0.0; 2],
            e52_reflexes_control_right_hand_index_finger_proximal_out_acc: [0.0; 1],
            e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_acc: [0.0; 1],
            e54_reflexes_control_right_hand_middle_finger_proximal_error_acc: [0.0; 3],
            e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_acc: [0.0; 2],
            e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_acc: [0.0; 2],
            e57_reflexes_control_right_hand_middle_finger_proximal_out_acc: [0.0; 1],
            e58_reflexes_gate_right_hand_middle_finger_distal_inhib_acc: [0.0; 1],
            e59_reflexes_control_right_hand_middle_finger_distal_error_acc: [0.0; 3],
            e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_acc: [0.0; 2],
            e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_acc: [0.0; 2],
            e62_reflexes_control_right_hand_middle_finger_distal_out_acc: [0.0; 1],
            n3_command_in: [0.0; 9],
            n4_primitives_hand_cylinder_start_in: [0.0; 1],
            n4_primitives_hand_cylinder_start_out: [0.0; 1],
            n5_primitives_hand_cylinder_opening_in: [0.0; 1],
            n5_primitives_hand_cylinder_opening_out: [0.0; 1],
            n6_primitives_hand_cylinder_osc_start_in: [0.0; 1],
            n6_primitives_hand_cylinder_osc_start_out: [0.0; 1],
            n7_primitives_hand_cylinder_osc_u_in: [0.0; 1],
            n7_primitives_hand_cylinder_osc_u_out: [0.0; 1],
            n8_primitives_hand_cylinder_osc_active_in: [0.0; 1],
            n8_primitives_hand_cylinder_osc_active_out: [0.0; 1],
            n9_primitives_hand_cylinder_osc_opening_in: [0.0; 1],
            n9_primitives_hand_cylinder_osc_opening_out: [0.0; 1],
            n10_primitives_hand_cylinder_osc_kick_in: [0.0; 1],
            n10_primitives_hand_cylinder_osc_kick_out: [0.0; 1],
            n11_primitives_hand_pinch_start_in: [0.0; 1],
            n11_primitives_hand_pinch_start_out: [0.0; 1],
            n12_primitives_hand_pinch_opening_in: [0.0; 1],
            n12_primitives_hand_pinch_opening_out: [0.0; 1],
            n13_primitives_hand_pinch_osc_start_in: [0.0; 1],
            n13_primitives_hand_pinch_osc_start_out: [0.0; 1],
            n14_primitives_hand_pinch_osc_u_in: [0.0; 1],
            n14_primitives_hand_pinch_osc_u_out: [0.0; 1],
            n15_primitives_hand_pinch_osc_active_in: [0.0; 1],
            n15_primitives_hand_pinch_osc_active_out: [0.0; 1],
            n16_primitives_hand_pinch_osc_opening_in: [0.0; 1],
            n16_primitives_hand_pinch_osc_opening_out: [0.0; 1],
            n17_primitives_hand_pinch_osc_kick_in: [0.0; 1],
            n17_primitives_hand_pinch_osc_kick_out: [0.0; 1],
            n18_primitives_hand_sphere_start_in: [0.0; 1],
            n18_primitives_hand_sphere_start_out: [0.0; 1],
            n19_primitives_hand_sphere_opening_in: [0.0; 1],
            n19_primitives_hand_sphere_opening_out: [0.0; 1],
            n20_primitives_hand_sphere_osc_start_in: [0.0; 1],
            n20_primitives_hand_sphere_osc_start_out: [0.0; 1],
            n21_primitives_hand_sphere_osc_u_in: [0.0; 1],
            n21_primitives_hand_sphere_osc_u_out: [0.0; 1],
            n22_primitives_hand_sphere_osc_active_in: [0.0; 1],
            n22_primitives_hand_sphere_osc_active_out: [0.0; 1],
            n23_primitives_hand_sphere_osc_opening_in: [0.0; 1],
            n23_primitives_hand_sphere_osc_opening_out: [0.0; 1],
            n24_primitives_hand_sphere_osc_kick_in: [0.0; 1],
            n24_primitives_hand_sphere_osc_kick_out: [0.0; 1],
            n25_primitives_hand_rest_start_in: [0.0; 1],
            n25_primitives_hand_rest_start_out: [0.0; 1],
            n26_primitives_hand_rest_opening_in: [0.0; 1],
            n26_primitives_hand_rest_opening_out: [0.0; 1],
            n27_primitives_hand_rest_osc_start_in: [0.0; 1],
            n27_primitives_hand_rest_osc_start_out: [0.0; 1],
            n28_primitives_hand_rest_osc_u_in: [0.0; 1],
            n28_primitives_hand_rest_osc_u_out: [0.0; 1],
            n29_primitives_hand_rest_osc_active_in: [0.0; 1],
            n29_primitives_hand_rest_osc_active_out: [0.0; 1],
            n30_primitives_hand_rest_osc_opening_in: [0.0; 1],
            n30_primitives_hand_rest_osc_opening_out: [0.0; 1],
            n31_primitives_hand_rest_osc_kick_in: [0.0; 1],
            n31_primitives_hand_rest_osc_kick_out: [0.0; 1],
            n32_primitives_finger_thumb_u_in: [0.0; 1],
            n32_primitives_finger_thumb_u_out: [0.0; 1],
            n33_primitives_finger_thumb_inhibit_in: [0.0; 1],
            n33_primitives_finger_thumb_inhibit_out: [0.0; 1],
            n34_primitives_finger_thumb_open_in: [0.0; 1],
            n34_primitives_finger_thumb_open_out: [0.0; 1],
            n35_primitives_finger_thumb_opposition_u_in: [0.0; 1],
            n35_primitives_finger_thumb_opposition_u_out: [0.0; 1],
            n36_primitives_finger_thumb_opposition_inhibit_in: [0.0; 1],
            n36_primitives_finger_thumb_opposition_inhibit_out: [0.0; 1],
            n37_primitives_finger_thumb_opposition_open_in: [0.0; 1],
            n37_primitives_finger_thumb_opposition_open_out: [0.0; 1],
            n38_primitives_finger_index_u_in: [0.0; 1],
            n38_primitives_finger_index_u_out: [0.0; 1],
            n39_primitives_finger_index_inhibit_in: [0.0; 1],
            n39_primitives_finger_index_inhibit_out: [0.0; 1],
            n40_primitives_finger_index_open_in: [0.0; 1],
            n40_primitives_finger_index_open_out: [0.0; 1],
            n41_primitives_finger_middle_u_in: [0.0; 1],
            n41_primitives_finger_middle_u_out: [0.0; 1],
            n42_primitives_finger_middle_inhibit_in: [0.0; 1],
            n42_primitives_finger_middle_inhibit_out: [0.0; 1],
            n43_primitives_finger_middle_open_in: [0.0; 1],
            n43_primitives_finger_middle_open_out: [0.0; 1],
            n44_primitives_finger_ring_u_in: [0.0; 1],
            n44_primitives_finger_ring_u_out: [0.0; 1],
            n45_primitives_finger_ring_inhibit_in: [0.0; 1],
            n45_primitives_finger_ring_inhibit_out: [0.0; 1],
            n46_primitives_finger_ring_open_in: [0.0; 1],
            n46_primitives_finger_ring_open_out: [0.0; 1],
            n47_primitives_finger_pinky_u_in: [0.0; 1],
            n47_primitives_finger_pinky_u_out: [0.0; 1],
            n48_primitives_finger_pinky_inhibit_in: [0.0; 1],
            n48_primitives_finger_pinky_inhibit_out: [0.0; 1],
            n49_primitives_finger_pinky_open_in: [0.0; 1],
            n49_primitives_finger_pinky_open_out: [0.0; 1],
            n50_primitives_finger_finger_spread_u_in: [0.0; 1],
            n50_primitives_finger_finger_spread_u_out: [0.0; 1],
            n51_primitives_finger_finger_spread_inhibit_in: [0.0; 1],
            n51_primitives_finger_finger_spread_inhibit_out: [0.0; 1],
            n52_primitives_finger_finger_spread_open_in: [0.0; 1],
            n52_primitives_finger_finger_spread_open_out: [0.0; 1],
            n53_reflexes_contact_right_hand_thumb_flexion_position_in: [0.0; 1],
            n53_reflexes_contact_right_hand_thumb_flexion_position_out: [0.0; 1],
            n54_reflexes_contact_right_hand_thumb_flexion_effort_in: [0.0; 1],
            n54_reflexes_contact_right_hand_thumb_flexion_effort_out: [0.0; 1],
            n55_reflexes_contact_right_hand_thumb_flexion_release_in: [0.0; 1],
            n55_reflexes_contact_right_hand_thumb_flexion_release_out: [0.0; 1],
            n56_reflexes_contact_right_hand_thumb_flexion_contact_in: [0.0; 1],
            n56_reflexes_contact_right_hand_thumb_flexion_contact_out: [0.0; 1],
            n57_reflexes_contact_right_hand_thumb_flexion_one_in: [0.0; 0],
            n57_reflexes_contact_right_hand_thumb_flexion_one_out: [0.0; 1],
            n58_reflexes_contact_right_hand_index_finger_distal_position_in: [0.0; 1],
            n58_reflexes_contact_right_hand_index_finger_distal_position_out: [0.0; 1],
            n59_reflexes_contact_right_hand_index_finger_distal_effort_in: [0.0; 1],
            n59_reflexes_contact_right_hand_index_finger_distal_effort_out: [0.0; 1],
            n60_reflexes_contact_right_hand_index_finger_distal_release_in: [0.0; 1],
            n60_reflexes_contact_right_hand_index_finger_distal_release_out: [0.0; 1],
            n61_reflexes_contact_right_hand_index_finger_distal_contact_in: [0.0; 1],
            n61_reflexes_contact_right_hand_index_finger_distal_contact_out: [0.0; 1],
            n62_reflexes_contact_right_hand_index_finger_distal_one_in: [0.0; 0],
            n62_reflexes_contact_right_hand_index_finger_distal_one_out: [0.0; 1],
            n63_reflexes_contact_right_hand_index_finger_proximal_position_in: [0.0; 1],
            n63_reflexes_contact_right_hand_index_finger_proximal_position_out: [0.0; 1],
            n64_reflexes_contact_right_hand_index_finger_proximal_effort_in: [0.0; 1],
            n64_reflexes_contact_right_hand_index_finger_proximal_effort_out: [0.0; 1],
            n65_reflexes_contact_right_hand_index_finger_proximal_release_in: [0.0; 1],
            n65_reflexes_contact_right_hand_index_finger_proximal_release_out: [0.0; 1],
            n66_reflexes_contact_right_hand_index_finger_proximal_contact_in: [0.0; 1],
            n66_reflexes_contact_right_hand_index_finger_proximal_contact_out: [0.0; 1],
            n67_reflexes_contact_right_hand_index_finger_proximal_one_in: [0.0; 0],
            n67_reflexes_contact_right_hand_index_finger_proximal_one_out: [0.0; 1],
            n68_reflexes_contact_right_hand_middle_finger_proximal_position_in: [0.0; 1],
            n68_reflexes_contact_right_hand_middle_finger_proximal_position_out: [0.0; 1],
            n69_reflexes_contact_right_hand_middle_finger_proximal_effort_in: [0.0; 1],
            n69_reflexes_contact_right_hand_middle_finger_proximal_effort_out: [0.0; 1],
            n70_reflexes_contact_right_hand_middle_finger_proximal_release_in: [0.0; 1],
            n70_reflexes_contact_right_hand_middle_finger_proximal_release_out: [0.0; 1],
            n71_reflexes_contact_right_hand_middle_finger_proximal_contact_in: [0.0; 1],
            n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out: [0.0; 1],
            n72_reflexes_contact_right_hand_middle_finger_proximal_one_in: [0.0; 0],
            n72_reflexes_contact_right_hand_middle_finger_proximal_one_out: [0.0; 1],
            n73_reflexes_contact_right_hand_middle_finger_distal_position_in: [0.0; 1],
            n73_reflexes_contact_right_hand_middle_finger_distal_position_out: [0.0; 1],
            n74_reflexes_contact_right_hand_middle_finger_distal_effort_in: [0.0; 1],
            n74_reflexes_contact_right_hand_middle_finger_distal_effort_out: [0.0; 1],
            n75_reflexes_contact_right_hand_middle_finger_distal_release_in: [0.0; 1],
            n75_reflexes_contact_right_hand_middle_finger_distal_release_out: [0.0; 1],
            n76_reflexes_contact_right_hand_middle_finger_distal_contact_in: [0.0; 1],
            n76_reflexes_contact_right_hand_middle_finger_distal_contact_out: [0.0; 1],
            n77_reflexes_contact_right_hand_middle_finger_distal_one_in: [0.0; 0],
            n77_reflexes_contact_right_hand_middle_finger_distal_one_out: [0.0; 1],
            n78_reflexes_gate_right_hand_thumb_flexion_contact_in: [0.0; 1],
            n78_reflexes_gate_right_hand_thumb_flexion_contact_out: [0.0; 1],
            n79_reflexes_gate_right_hand_thumb_flexion_gate_in: [0.0; 1],
            n79_reflexes_gate_right_hand_thumb_flexion_gate_out: [0.0; 1],
            n80_reflexes_gate_right_hand_thumb_flexion_tonic_in: [0.0; 0],
            n80_reflexes_gate_right_hand_thumb_flexion_tonic_out: [0.0; 1],
            n81_reflexes_control_right_hand_thumb_flexion_target_in: [0.0; 1],
            n81_reflexes_control_right_hand_thumb_flexion_target_out: [0.0; 1],
            n82_reflexes_control_right_hand_thumb_flexion_effort_in: [0.0; 1],
            n82_reflexes_control_right_hand_thumb_flexion_effort_out: [0.0; 1],
            n83_reflexes_control_right_hand_thumb_flexion_inhibit_in: [0.0; 1],
            n83_reflexes_control_right_hand_thumb_flexion_inhibit_out: [0.0; 1],
            n84_reflexes_control_right_hand_thumb_flexion_y_in: [0.0; 1],
            n84_reflexes_control_right_hand_thumb_flexion_y_out: [0.0; 1],
            n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_in: [0.0; 1],
            n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_out: [0.0; 1],
            n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_in: [0.0; 1],
            n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_out: [0.0; 1],
            n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_in: [0.0; 1],
            n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_out: [0.0; 1],
            n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_in: [0.0; 1],
            n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_out: [0.0; 1],
            n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_in: [0.0; 1],
            n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_out: [0.0; 1],
            n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_in: [0.0; 1],
            n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_out: [0.0; 1],
            n91_reflexes_target_right_hand_thumb_flexion_in: [0.0; 0],
            n91_reflexes_target_right_hand_thumb_flexion_out: [0.0; 1],
            n92_reflexes_gate_right_hand_index_finger_distal_contact_in: [0.0; 1],
            n92_reflexes_gate_right_hand_index_finger_distal_contact_out: [0.0; 1],
            n93_reflexes_gate_right_hand_index_finger_distal_gate_in: [0.0; 1],
            n93_reflexes_gate_right_hand_index_finger_distal_gate_out: [0.0; 1],
            n94_reflexes_gate_right_hand_index_finger_distal_tonic_in: [0.0; 0],
            n94_reflexes_gate_right_hand_index_finger_distal_tonic_out: [0.0; 1],
            n95_reflexes_control_right_hand_index_finger_distal_target_in: [0.0; 1],
            n95_reflexes_control_right_hand_index_finger_distal_target_out: [0.0; 1],
            n96_reflexes_control_right_hand_index_finger_distal_effort_in: [0.0; 1],
            n96_reflexes_control_right_hand_index_finger_distal_effort_out: [0.0; 1],
            n97_reflexes_control_right_hand_index_finger_distal_inhibit_in: [0.0; 1],
            n97_reflexes_control_right_hand_index_finger_distal_inhibit_out: [0.0; 1],
            n98_reflexes_control_right_hand_index_finger_distal_y_in: [0.0; 1],
            n98_reflexes_control_right_hand_index_finger_distal_y_out: [0.0; 1],
            n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_in: [0.0; 1],
            n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_out: [0.0; 1],
            n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_in: [0.0; 1],
            n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_out: [0.0; 1],
            n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_in: [0.0; 1],
            n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_out: [0.0; 1],
            n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_in: [0.0; 1],
            n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_out: [0.0; 1],
            n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_in: [0.0; 1],
            n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_out: [0.0; 1],
            n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_in: [0.0; 1],
            n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_out: [0.0; 1],
            n105_reflexes_target_right_hand_index_finger_distal_in: [0.0; 0],
            n105_reflexes_target_right_hand_index_finger_distal_out: [0.0; 1],
            n106_reflexes_gate_right_hand_index_finger_proximal_contact_in: [0.0; 1],
            n106_reflexes_gate_right_hand_index_finger_proximal_contact_out: [0.0; 1],
            n107_reflexes_gate_right_hand_index_finger_proximal_gate_in: [0.0; 1],
            n107_reflexes_gate_right_hand_index_finger_proximal_gate_out: [0.0; 1],
            n108_reflexes_gate_right_hand_index_finger_proximal_tonic_in: [0.0; 0],
            n108_reflexes_gate_right_hand_index_finger_proximal_tonic_out: [0.0; 1],
            n109_reflexes_control_right_hand_index_finger_proximal_target_in: [0.0; 1],
            n109_reflexes_control_right_hand_index_finger_proximal_target_out: [0.0; 1],
            n110_reflexes_control_right_hand_index_finger_proximal_effort_in: [0.0; 1],
            n110_reflexes_control_right_hand_index_finger_proximal_effort_out: [0.0; 1],
            n111_reflexes_control_right_hand_index_finger_proximal_inhibit_in: [0.0; 1],
            n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out: [0.0; 1],
            n112_reflexes_control_right_hand_index_finger_proximal_y_in: [0.0; 1],
            n112_reflexes_control_right_hand_index_finger_proximal_y_out: [0.0; 1],
            n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_in: [0.0; 1],
            n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_out: [0.0; 1],
            n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_in: [0.0; 1],
            n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_out: [0.0; 1],
            n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_in: [0.0; 1],
            n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_out: [0.0; 1],
            n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_in: [0.0; 1],
            n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_out: [0.0; 1],
            n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_in: [0.0; 1],
            n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_out: [0.0; 1],
            n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_in: [0.0; 1],
            n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_out: [0.0; 1],
            n119_reflexes_target_right_hand_index_finger_proximal_in: [0.0; 0],
            n119_reflexes_target_right_hand_index_finger_proximal_out: [0.0; 1],
            n120_reflexes_gate_right_hand_middle_finger_proximal_contact_in: [0.0; 1],
            n120_reflexes_gate_right_hand_middle_finger_proximal_contact_out: [0.0; 1],
            n121_reflexes_gate_right_hand_middle_finger_proximal_gate_in: [0.0; 1],
            n121_reflexes_gate_right_hand_middle_finger_proximal_gate_out: [0.0; 1],
            n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_in: [0.0; 0],
            n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_out: [0.0; 1],
            n123_reflexes_control_right_hand_middle_finger_proximal_target_in: [0.0; 1],
            n123_reflexes_control_right_hand_middle_finger_proximal_target_out: [0.0; 1],
            n124_reflexes_control_right_hand_middle_finger_proximal_effort_in: [0.0; 1],
            n124_reflexes_control_right_hand_middle_finger_proximal_effort_out: [0.0; 1],
            n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_in: [0.0; 1],
            n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out: [0.0; 1],
            n126_reflexes_control_right_hand_middle_finger_proximal_y_in: [0.0; 1],
            n126_reflexes_control_right_hand_middle_finger_proximal_y_out: [0.0; 1],
            n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_in: [0.0; 1],
            n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_out: [0.0; 1],
            n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_in: [0.0; 1],
            n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_out: [0.0; 1],
            n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_in: [0.0; 1],
            n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_out: [0.0; 1],
            n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_in: [0.0; 1],
            n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_out: [0.0; 1],
            n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_in: [0.0; 1],
            n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_out: [0.0; 1],
            n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_in: [0.0; 1],
            n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_out: [0.0; 1],
            n133_reflexes_target_right_hand_middle_finger_proximal_in: [0.0; 0],
            n133_reflexes_target_right_hand_middle_finger_proximal_out: [0.0; 1],
            n134_reflexes_gate_right_hand_middle_finger_distal_contact_in: [0.0; 1],
            n134_reflexes_gate_right_hand_middle_finger_distal_contact_out: [0.0; 1],
            n135_reflexes_gate_right_hand_middle_finger_distal_gate_in: [0.0; 1],
            n135_reflexes_gate_right_hand_middle_finger_distal_gate_out: [0.0; 1],
            n136_reflexes_gate_right_hand_middle_finger_distal_tonic_in: [0.0; 0],
            n136_reflexes_gate_right_hand_middle_finger_distal_tonic_out: [0.0; 1],
            n137_reflexes_control_right_hand_middle_finger_distal_target_in: [0.0; 1],
            n137_reflexes_control_right_hand_middle_finger_distal_target_out: [0.0; 1],
            n138_reflexes_control_right_hand_middle_finger_distal_effort_in: [0.0; 1],
            n138_reflexes_control_right_hand_middle_finger_distal_effort_out: [0.0; 1],
            n139_reflexes_control_right_hand_middle_finger_distal_inhibit_in: [0.0; 1],
            n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out: [0.0; 1],
            n140_reflexes_control_right_hand_middle_finger_distal_y_in: [0.0; 1],
            n140_reflexes_control_right_hand_middle_finger_distal_y_out: [0.0; 1],
            n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_in: [0.0; 1],
            n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_out: [0.0; 1],
            n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_in: [0.0; 1],
            n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_out: [0.0; 1],
            n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_in: [0.0; 1],
            n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_out: [0.0; 1],
            n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_in: [0.0; 1],
            n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_out: [0.0; 1],
            n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_in: [0.0; 1],
            n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_out: [0.0; 1],
            n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_in: [0.0; 1],
            n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_out: [0.0; 1],
            n147_reflexes_target_right_hand_middle_finger_distal_in: [0.0; 0],
            n147_reflexes_target_right_hand_middle_finger_distal_out: [0.0; 1],
            e0_primitives_hand_cylinder_osc_osc_in: [0.0; 2],
            e0_primitives_hand_cylinder_osc_osc_v: *E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_V0,
            e0_primitives_hand_cylinder_osc_osc_r: [0; 200],
            e0_primitives_hand_cylinder_osc_osc_p: [0.0; 200],
            e0_primitives_hand_cylinder_osc_osc_spk: snnc_runtime::Spikes::new(),
            e1_primitives_hand_cylinder_state_in: [0.0; 2],
            e1_primitives_hand_cylinder_state_v: *E1_PRIMITIVES_HAND_CYLINDER_STATE_V0,
            e1_primitives_hand_cylinder_state_r: [0; 200],
            e1_primitives_hand_cylinder_state_p: [0.0; 200],
            e1_primitives_hand_cylinder_state_spk: snnc_runtime::Spikes::new(),
            e2_primitives_hand_pinch_osc_osc_in: [0.0; 2],
            e2_primitives_hand_pinch_osc_osc_v: *E2_PRIMITIVES_HAND_PINCH_OSC_OSC_V0,
            e2_primitives_hand_pinch_osc_osc_r: [0; 200],
            e2_primitives_hand_pinch_osc_osc_p: [0.0; 200],
            e2_primitives_hand_pinch_osc_osc_spk: snnc_runtime::Spikes::new(),
            e3_primitives_hand_pinch_state_in: [0.0; 2],
            e3_primitives_hand_pinch_state_v: *E3_PRIMITIVES_HAND_PINCH_STATE_V0,
            e3_primitives_hand_pinch_state_r: [0; 200],
            e3_primitives_hand_pinch_state_p: [0.0; 200],
            e3_primitives_hand_pinch_state_spk: snnc_runtime::Spikes::new(),
            e4_primitives_hand_sphere_osc_osc_in: [0.0; 2],
            e4_primitives_hand_sphere_osc_osc_v: *E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_V0,
            e4_primitives_hand_sphere_osc_osc_r: [0; 200],
            e4_primitives_hand_sphere_osc_osc_p: [0.0; 200],
            e4_primitives_hand_sphere_osc_osc_spk: snnc_runtime::Spikes::new(),
            e5_primitives_hand_sphere_state_in: [0.0; 2],
            e5_primitives_hand_sphere_state_v: *E5_PRIMITIVES_HAND_SPHERE_STATE_V0,
            e5_primitives_hand_sphere_state_r: [0; 200],
            e5_primitives_hand_sphere_state_p: [0.0; 200],
            e5_primitives_hand_sphere_state_spk: snnc_runtime::Spikes::new(),
            e6_primitives_hand_rest_osc_osc_in: [0.0; 2],
            e6_primitives_hand_rest_osc_osc_v: *E6_PRIMITIVES_HAND_REST_OSC_OSC_V0,
            e6_primitives_hand_rest_osc_osc_r: [0; 200],
            e6_primitives_hand_rest_osc_osc_p: [0.0; 200],
            e6_primitives_hand_rest_osc_osc_spk: snnc_runtime::Spikes::new(),
            e7_primitives_hand_rest_state_in: [0.0; 2],
            e7_primitives_hand_rest_state_v: *E7_PRIMITIVES_HAND_REST_STATE_V0,
            e7_primitives_hand_rest_state_r: [0; 200],
            e7_primitives_hand_rest_state_p: [0.0; 200],
            e7_primitives_hand_rest_state_spk: snnc_runtime::Spikes::new(),
            e8_primitives_finger_thumb_error_in: [0.0; 1],
            e8_primitives_finger_thumb_error_v: *E8_PRIMITIVES_FINGER_THUMB_ERROR_V0,
            e8_primitives_finger_thumb_error_r: [0; 200],
            e8_primitives_finger_thumb_error_p: [0.0; 200],
            e8_primitives_finger_thumb_error_spk: snnc_runtime::Spikes::new(),
            e9_primitives_finger_thumb_act_in: [0.0; 1],
            e9_primitives_finger_thumb_act_v: *E9_PRIMITIVES_FINGER_THUMB_ACT_V0,
            e9_primitives_finger_thumb_act_r: [0; 200],
            e9_primitives_finger_thumb_act_p: [0.0; 200],
            e9_primitives_finger_thumb_act_spk: snnc_runtime::Spikes::new(),
            e10_primitives_finger_thumb_opposition_error_in: [0.0; 1],
            e10_primitives_finger_thumb_opposition_error_v: *E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_V0,
            e10_primitives_finger_thumb_opposition_error_r: [0; 200],
            e10_primitives_finger_thumb_opposition_error_p: [0.0; 200],
            e10_primitives_finger_thumb_opposition_error_spk: snnc_runtime::Spikes::new(),
            e11_primitives_finger_thumb_opposition_act_in: [0.0; 1],
            e11_primitives_finger_thumb_opposition_act_v: *E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_V0,
            e11_primitives_finger_thumb_opposition_act_r: [0; 200],
            e11_primitives_finger_thumb_opposition_act_p: [0.0; 200],
            e11_primitives_finger_thumb_opposition_act_spk: snnc_runtime::Spikes::new(),
            e12_primitives_finger_index_error_in: [0.0; 1],
            e12_primitives_finger_index_error_v: *E12_PRIMITIVES_FINGER_INDEX_ERROR_V0,
            e12_primitives_finger_index_error_r: [0; 200],
            e12_primitives_finger_index_error_p: [0.0; 200],
            e12_primitives_finger_index_error_spk: snnc_runtime::Spikes::new(),
            e13_primitives_finger_index_act_in: [0.0; 1],
            e13_primitives_finger_index_act_v: *E13_PRIMITIVES_FINGER_INDEX_ACT_V0,
            e13_primitives_finger_index_act_r: [0; 200],
            e13_primitives_finger_index_act_p: [0.0; 200],
            e13_primitives_finger_index_act_spk: snnc_runtime::Spikes::new(),
            e14_primitives_finger_middle_error_in: [0.0; 1],
            e14_primitives_finger_middle_error_v: *E14_PRIMITIVES_FINGER_MIDDLE_ERROR_V0,
            e14_primitives_finger_middle_error_r: [0; 200],
            e14_primitives_finger_middle_error_p: [0.0; 200],
            e14_primitives_finger_middle_error_spk: snnc_runtime::Spikes::new(),
            e15_primitives_finger_middle_act_in: [0.0; 1],
            e15_primitives_finger_middle_act_v: *E15_PRIMITIVES_FINGER_MIDDLE_ACT_V0,
            e15_primitives_finger_middle_act_r: [0; 200],
            e15_primitives_finger_middle_act_p: [0.0; 200],
            e15_primitives_finger_middle_act_spk: snnc_runtime::Spikes::new(),
            e16_primitives_finger_ring_error_in: [0.0; 1],
            e16_primitives_finger_ring_error_v: *E16_PRIMITIVES_FINGER_RING_ERROR_V0,
            e16_primitives_finger_ring_error_r: [0; 200],
            e16_primitives_finger_ring_error_p: [0.0; 200],
            e16_primitives_finger_ring_error_spk: snnc_runtime::Spikes::new(),
            e17_primitives_finger_ring_act_in: [0.0; 1],
            e17_primitives_finger_ring_act_v: *E17_PRIMITIVES_FINGER_RING_ACT_V0,
            e17_primitives_finger_ring_act_r: [0; 200],
            e17_primitives_finger_ring_act_p: [0.0; 200],
            e17_primitives_finger_ring_act_spk: snnc_runtime::Spikes::new(),
            e18_primitives_finger_pinky_error_in: [0.0; 1],
            e18_primitives_finger_pinky_error_v: *E18_PRIMITIVES_FINGER_PINKY_ERROR_V0,
            e18_primitives_finger_pinky_error_r: [0; 200],
            e18_primitives_finger_pinky_error_p: [0.0; 200],
            e18_primitives_finger_pinky_error_spk: snnc_runtime::Spikes::new(),
            e19_primitives_finger_pinky_act_in: [0.0; 1],
            e19_primitives_finger_pinky_act_v: *E19_PRIMITIVES_FINGER_PINKY_ACT_V0,
            e19_primitives_finger_pinky_act_r: [0; 200],
            e19_primitives_finger_pinky_act_p: [0.0; 200],
            e19_primitives_finger_pinky_act_spk: snnc_runtime::Spikes::new(),
            e20_primitives_finger_finger_spread_error_in: [0.0; 1],
            e20_primitives_finger_finger_spread_error_v: *E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_V0,
            e20_primitives_finger_finger_spread_error_r: [0; 200],
            e20_primitives_finger_finger_spread_error_p: [0.0; 200],
            e20_primitives_finger_finger_spread_error_spk: snnc_runtime::Spikes::new(),
            e21_primitives_finger_finger_spread_act_in: [0.0; 1],
            e21_primitives_finger_finger_spread_act_v: *E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_V0,
            e21_primitives_finger_finger_spread_act_r: [0; 200],
            e21_primitives_finger_finger_spread_act_p: [0.0; 200],
            e21_primitives_finger_finger_spread_act_spk: snnc_runtime::Spikes::new(),
            e22_reflexes_opening_in: [0.0; 1],
            e22_reflexes_opening_v: *E22_REFLEXES_OPENING_V0,
            e22_reflexes_opening_r: [0; 350],
            e22_reflexes_opening_p: [0.0; 350],
            e22_reflexes_opening_spk: snnc_runtime::Spikes::new(),
            e23_reflexes_contact_right_hand_thumb_flexion_motion_in: [0.0; 2],
            e23_reflexes_contact_right_hand_thumb_flexion_motion_v: *E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_V0,
            e23_reflexes_contact_right_hand_thumb_flexion_motion_r: [0; 400],
            e23_reflexes_contact_right_hand_thumb_flexion_motion_p: [0.0; 400],
            e23_reflexes_contact_right_hand_thumb_flexion_motion_spk: snnc_runtime::Spikes::new(),
            e24_reflexes_contact_right_hand_thumb_flexion_inter_in: [0.0; 1],
            e24_reflexes_contact_right_hand_thumb_flexion_inter_v: *E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_V0,
            e24_reflexes_contact_right_hand_thumb_flexion_inter_r: [0; 200],
            e24_reflexes_contact_right_hand_thumb_flexion_inter_p: [0.0; 200],
            e24_reflexes_contact_right_hand_thumb_flexion_inter_spk: snnc_runtime::Spikes::new(),
            e25_reflexes_contact_right_hand_thumb_flexion_speed_in: [0.0; 1],
            e25_reflexes_contact_right_hand_thumb_flexion_speed_v: *E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_V0,
            e25_reflexes_contact_right_hand_thumb_flexion_speed_r: [0; 100],
            e25_reflexes_contact_right_hand_thumb_flexion_speed_p: [0.0; 100],
            e25_reflexes_contact_right_hand_thumb_flexion_speed_spk: snnc_runtime::Spikes::new(),
            e26_reflexes_contact_right_hand_index_finger_distal_motion_in: [0.0; 2],
            e26_reflexes_contact_right_hand_index_finger_distal_motion_v: *E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_V0,
            e26_reflexes_contact_right_hand_index_finger_distal_motion_r: [0; 400],
            e26_reflexes_contact_right_hand_index_finger_distal_motion_p: [0.0; 400],
            e26_reflexes_contact_right_hand_index_finger_distal_motion_spk: snnc_runtime::Spikes::new(),
            e27_reflexes_contact_right_hand_index_finger_distal_inter_in: [0.0; 1],
            e27_reflexes_contact_right_hand_index_finger_distal_inter_v: *E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_V0,
            e27_reflexes_contact_right_hand_index_finger_distal_inter_r: [0; 200],
            e27_reflexes_contact_right_hand_index_finger_distal_inter_p: [0.0; 200],
            e27_reflexes_contact_right_hand_index_finger_distal_inter_spk: snnc_runtime::Spikes::new(),
            e28_reflexes_contact_right_hand_index_finger_distal_speed_in: [0.0; 1],
            e28_reflexes_contact_right_hand_index_finger_distal_speed_v: *E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_V0,
            e28_reflexes_contact_right_hand_index_finger_distal_speed_r: [0; 100],
            e28_reflexes_contact_right_hand_index_finger_distal_speed_p: [0.0; 100],
            e28_reflexes_contact_right_hand_index_finger_distal_speed_spk: snnc_runtime::Spikes::new(),
            e29_reflexes_contact_right_hand_index_finger_proximal_motion_in: [0.0; 2],
            e29_reflexes_contact_right_hand_index_finger_proximal_motion_v: *E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_V0,
            e29_reflexes_contact_right_hand_index_finger_proximal_motion_r: [0; 400],
            e29_reflexes_contact_right_hand_index_finger_proximal_motion_p: [0.0; 400],
            e29_reflexes_contact_right_hand_index_finger_proximal_motion_spk: snnc_runtime::Spikes::new(),
            e30_reflexes_contact_right_hand_index_finger_proximal_inter_in: [0.0; 1],
            e30_reflexes_contact_right_hand_index_finger_proximal_inter_v: *E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_V0,
            e30_reflexes_contact_right_hand_index_finger_proximal_inter_r: [0; 200],
            e30_reflexes_contact_right_hand_index_finger_proximal_inter_p: [0.0; 200],
            e30_reflexes_contact_right_hand_index_finger_proximal_inter_spk: snnc_runtime::Spikes::new(),
            e31_reflexes_contact_right_hand_index_finger_proximal_speed_in: [0.0; 1],
            e31_reflexes_contact_right_hand_index_finger_proximal_speed_v: *E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_V0,
            e31_reflexes_contact_right_hand_index_finger_proximal_speed_r: [0; 100],
            e31_reflexes_contact_right_hand_index_finger_proximal_speed_p: [0.0; 100],
            e31_reflexes_contact_right_hand_index_finger_proximal_speed_spk: snnc_runtime::Spikes::new(),
            e32_reflexes_contact_right_hand_middle_finger_proximal_motion_in: [0.0; 2],
            e32_reflexes_contact_right_hand_middle_finger_proximal_motion_v: *E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_V0,
            e32_reflexes_contact_right_hand_middle_finger_proximal_motion_r: [0; 400],
            e32_reflexes_contact_right_hand_middle_finger_proximal_motion_p: [0.0; 400],
            e32_reflexes_contact_right_hand_middle_finger_proximal_motion_spk: snnc_runtime::Spikes::new(),
            e33_reflexes_contact_right_hand_middle_finger_proximal_inter_in: [0.0; 1],
            e33_reflexes_contact_right_hand_middle_finger_proximal_inter_v: *E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_V0,
            e33_reflexes_contact_right_hand_middle_finger_proximal_inter_r: [0; 200],
            e33_reflexes_contact_right_hand_middle_finger_proximal_inter_p: [0.0; 200],
            e33_reflexes_contact_right_hand_middle_finger_proximal_inter_spk: snnc_runtime::Spikes::new(),
            e34_reflexes_contact_right_hand_middle_finger_proximal_speed_in: [0.0; 1],
            e34_reflexes_contact_right_hand_middle_finger_proximal_speed_v: *E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_V0,
            e34_reflexes_contact_right_hand_middle_finger_proximal_speed_r: [0; 100],
            e34_reflexes_contact_right_hand_middle_finger_proximal_speed_p: [0.0; 100],
            e34_reflexes_contact_right_hand_middle_finger_proximal_speed_spk: snnc_runtime::Spikes::new(),
            e35_reflexes_contact_right_hand_middle_finger_distal_motion_in: [0.0; 2],
            e35_reflexes_contact_right_hand_middle_finger_distal_motion_v: *E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_V0,
            e35_reflexes_contact_right_hand_middle_finger_distal_motion_r: [0; 400],
            e35_reflexes_contact_right_hand_middle_finger_distal_motion_p: [0.0; 400],
            e35_reflexes_contact_right_hand_middle_finger_distal_motion_spk: snnc_runtime::Spikes::new(),
            e36_reflexes_contact_right_hand_middle_finger_distal_inter_in: [0.0; 1],
            e36_reflexes_contact_right_hand_middle_finger_distal_inter_v: *E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_V0,
            e36_reflexes_contact_right_hand_middle_finger_distal_inter_r: [0; 200],
            e36_reflexes_contact_right_hand_middle_finger_distal_inter_p: [0.0; 200],
            e36_reflexes_contact_right_hand_middle_finger_distal_inter_spk: snnc_runtime::Spikes::new(),
            e37_reflexes_contact_right_hand_middle_finger_distal_speed_in: [0.0; 1],
            e37_reflexes_contact_right_hand_middle_finger_distal_speed_v: *E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_V0,
            e37_reflexes_contact_right_hand_middle_finger_distal_speed_r: [0; 100],
            e37_reflexes_contact_right_hand_middle_finger_distal_speed_p: [0.0; 100],
            e37_reflexes_contact_right_hand_middle_finger_distal_speed_spk: snnc_runtime::Spikes::new(),
            e38_reflexes_gate_right_hand_thumb_flexion_inhib_in: [0.0; 1],
            e38_reflexes_gate_right_hand_thumb_flexion_inhib_v: *E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_V0,
            e38_reflexes_gate_right_hand_thumb_flexion_inhib_r: [0; 200],
            e38_reflexes_gate_right_hand_thumb_flexion_inhib_p: [0.0; 200],
            e38_reflexes_gate_right_hand_thumb_flexion_inhib_spk: snnc_runtime::Spikes::new(),
            e39_reflexes_control_right_hand_thumb_flexion_error_in: [0.0; 1],
            e39_reflexes_control_right_hand_thumb_flexion_error_v: *E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_V0,
            e39_reflexes_control_right_hand_thumb_flexion_error_r: [0; 500],
            e39_reflexes_control_right_hand_thumb_flexion_error_p: [0.0; 500],
            e39_reflexes_control_right_hand_thumb_flexion_error_spk: snnc_runtime::Spikes::new(),
            e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_in: [0.0; 1],
            e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_v: *E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_V0,
            e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_r: [0; 1000],
            e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_p: [0.0; 1000],
            e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_spk: snnc_runtime::Spikes::new(),
            e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_in: [0.0; 1],
            e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_v: *E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_V0,
            e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_r: [0; 1200],
            e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_p: [0.0; 1200],
            e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_spk: snnc_runtime::Spikes::new(),
            e42_reflexes_control_right_hand_thumb_flexion_out_in: [0.0; 1],
            e42_reflexes_control_right_hand_thumb_flexion_out_v: *E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_V0,
            e42_reflexes_control_right_hand_thumb_flexion_out_r: [0; 470],
            e42_reflexes_control_right_hand_thumb_flexion_out_p: [0.0; 470],
            e42_reflexes_control_right_hand_thumb_flexion_out_spk: snnc_runtime::Spikes::new(),
            e43_reflexes_gate_right_hand_index_finger_distal_inhib_in: [0.0; 1],
            e43_reflexes_gate_right_hand_index_finger_distal_inhib_v: *E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_V0,
            e43_reflexes_gate_right_hand_index_finger_distal_inhib_r: [0; 200],
            e43_reflexes_gate_right_hand_index_finger_distal_inhib_p: [0.0; 200],
            e43_reflexes_gate_right_hand_index_finger_distal_inhib_spk: snnc_runtime::Spikes::new(),
            e44_reflexes_control_right_hand_index_finger_distal_error_in: [0.0; 1],
            e44_reflexes_control_right_hand_index_finger_distal_error_v: *E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_V0,
            e44_reflexes_control_right_hand_index_finger_distal_error_r: [0; 500],
            e44_reflexes_control_right_hand_index_finger_distal_error_p: [0.0; 500],
            e44_reflexes_control_right_hand_index_finger_distal_error_spk: snnc_runtime::Spikes::new(),
            e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_in: [0.0; 1],
            e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_v: *E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_V0,
            e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_r: [0; 1000],
            e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_p: [0.0; 1000],
            e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_spk: snnc_runtime::Spikes::new(),
            e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_in: [0.0; 1],
            e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_v: *E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_V0,
            e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_r: [0; 1200],
            e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_p: [0.0; 1200],
            e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_spk: snnc_runtime::Spikes::new(),
            e47_reflexes_control_right_hand_index_finger_distal_out_in: [0.0; 1],
            e47_reflexes_control_right_hand_index_finger_distal_out_v: *E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_V0,
            e47_reflexes_control_right_hand_index_finger_distal_out_r: [0; 470],
            e47_reflexes_control_right_hand_index_finger_distal_out_p: [0.0; 470],
            e47_reflexes_control_right_hand_index_finger_distal_out_spk: snnc_runtime::Spikes::new(),
            e48_reflexes_gate_right_hand_index_finger_proximal_inhib_in: [0.0; 1],
            e48_reflexes_gate_right_hand_index_finger_proximal_inhib_v: *E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_V0,
            e48_reflexes_gate_right_hand_index_finger_proximal_inhib_r: [0; 200],
            e48_reflexes_gate_right_hand_index_finger_proximal_inhib_p: [0.0; 200],
            e48_reflexes_gate_right_hand_index_finger_proximal_inhib_spk: snnc_runtime::Spikes::new(),
            e49_reflexes_control_right_hand_index_finger_proximal_error_in: [0.0; 1],
            e49_reflexes_control_right_hand_index_finger_proximal_error_v: *E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_V0,
            e49_reflexes_control_right_hand_index_finger_proximal_error_r: [0; 500],
            e49_reflexes_control_right_hand_index_finger_proximal_error_p: [0.0; 500],
            e49_reflexes_control_right_hand_index_finger_proximal_error_spk: snnc_runtime::Spikes::new(),
            e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_in: [0.0; 1],
            e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_v: *E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_V0,
            e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_r: [0; 1000],
            e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_p: [0.0; 1000],
            e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_spk: snnc_runtime::Spikes::new(),
            e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_in: [0.0; 1],
            e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_v: *E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_V0,
            e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_r: [0; 1200],
            e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_p: [0.0; 1200],
            e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_spk: snnc_runtime::Spikes::new(),
            e52_reflexes_control_right_hand_index_finger_proximal_out_in: [0.0; 1],
            e52_reflexes_control_right_hand_index_finger_proximal_out_v: *E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_V0,
            e52_reflexes_control_right_hand_index_finger_proximal_out_r: [0; 470],
            e52_reflexes_control_right_hand_index_finger_proximal_out_p: [0.0; 470],
            e52_reflexes_control_right_hand_index_finger_proximal_out_spk: snnc_runtime::Spikes::new(),
            e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_in: [0.0; 1],
            e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_v: *E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_V0,
            e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_r: [0; 200],
            e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_p: [0.0; 200],
            e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_spk: snnc_runtime::Spikes::new(),
            e54_reflexes_control_right_hand_middle_finger_proximal_error_in: [0.0; 1],
            e54_reflexes_control_right_hand_middle_finger_proximal_error_v: *E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_V0,
            e54_reflexes_control_right_hand_middle_finger_proximal_error_r: [0; 500],
            e54_reflexes_control_right_hand_middle_finger_proximal_error_p: [0.0; 500],
            e54_reflexes_control_right_hand_middle_finger_proximal_error_spk: snnc_runtime::Spikes::new(),
            e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_in: [0.0; 1],
            e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_v: *E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_V0,
            e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_r: [0; 1000],
            e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_p: [0.0; 1000],
            e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_spk: snnc_runtime::Spikes::new(),
            e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_in: [0.0; 1],
            e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_v: *E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_V0,
            e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_r: [0; 1200],
            e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_p: [0.0; 1200],
            e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_spk: snnc_runtime::Spikes::new(),
            e57_reflexes_control_right_hand_middle_finger_proximal_out_in: [0.0; 1],
            e57_reflexes_control_right_hand_middle_finger_proximal_out_v: *E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_V0,
            e57_reflexes_control_right_hand_middle_finger_proximal_out_r: [0; 470],
            e57_reflexes_control_right_hand_middle_finger_proximal_out_p: [0.0; 470],
            e57_reflexes_control_right_hand_middle_finger_proximal_out_spk: snnc_runtime::Spikes::new(),
            e58_reflexes_gate_right_hand_middle_finger_distal_inhib_in: [0.0; 1],
            e58_reflexes_gate_right_hand_middle_finger_distal_inhib_v: *E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_V0,
            e58_reflexes_gate_right_hand_middle_finger_distal_inhib_r: [0; 200],
            e58_reflexes_gate_right_hand_middle_finger_distal_inhib_p: [0.0; 200],
            e58_reflexes_gate_right_hand_middle_finger_distal_inhib_spk: snnc_runtime::Spikes::new(),
            e59_reflexes_control_right_hand_middle_finger_distal_error_in: [0.0; 1],
            e59_reflexes_control_right_hand_middle_finger_distal_error_v: *E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_V0,
            e59_reflexes_control_right_hand_middle_finger_distal_error_r: [0; 500],
            e59_reflexes_control_right_hand_middle_finger_distal_error_p: [0.0; 500],
            e59_reflexes_control_right_hand_middle_finger_distal_error_spk: snnc_runtime::Spikes::new(),
            e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_in: [0.0; 1],
            e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_v: *E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_V0,
            e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_r: [0; 1000],
            e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_p: [0.0; 1000],
            e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_spk: snnc_runtime::Spikes::new(),
            e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_in: [0.0; 1],
            e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_v: *E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_V0,
            e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_r: [0; 1200],
            e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_p: [0.0; 1200],
            e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_spk: snnc_runtime::Spikes::new(),
            e62_reflexes_control_right_hand_middle_finger_distal_out_in: [0.0; 1],
            e62_reflexes_control_right_hand_middle_finger_distal_out_v: *E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_V0,
            e62_reflexes_control_right_hand_middle_finger_distal_out_r: [0; 470],
            e62_reflexes_control_right_hand_middle_finger_distal_out_p: [0.0; 470],
            e62_reflexes_control_right_hand_middle_finger_distal_out_spk: snnc_runtime::Spikes::new(),
            probe0_contact_right_hand_thumb_flexion: [0.0; 1],
            probe0_x: [0.0; 1],
            probe1_correction_y_right_hand_thumb_flexion: [0.0; 1],
            probe1_x: [0.0; 1],
            probe2_contact_right_hand_index_finger_distal: [0.0; 1],
            probe2_x: [0.0; 1],
            probe3_correction_y_right_hand_index_finger_distal: [0.0; 1],
            probe3_x: [0.0; 1],
            probe4_contact_right_hand_index_finger_proximal: [0.0; 1],
            probe4_x: [0.0; 1],
            probe5_correction_y_right_hand_index_finger_proximal: [0.0; 1],
            probe5_x: [0.0; 1],
            probe6_contact_right_hand_middle_finger_proximal: [0.0; 1],
            probe6_x: [0.0; 1],
            probe7_correction_y_right_hand_middle_finger_proximal: [0.0; 1],
            probe7_x: [0.0; 1],
            probe8_contact_right_hand_middle_finger_distal: [0.0; 1],
            probe8_x: [0.0; 1],
            probe9_correction_y_right_hand_middle_finger_distal: [0.0; 1],
            probe9_x: [0.0; 1],
            probe10_activation: [0.0; 4],
            probe11_commands: [0.0; 9],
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
        self
            .c143_reflexes_contact_right_hand_thumb_flexion_motion_reflexes_contact_right_hand_thumb_flexion_motion_line = snnc_runtime::synapse::Delay::new();
        self
            .c155_reflexes_contact_right_hand_index_finger_distal_motion_reflexes_contact_right_hand_index_finger_distal_motion_line = snnc_runtime::synapse::Delay::new();
        self
            .c167_reflexes_contact_right_hand_index_finger_proximal_motion_reflexes_contact_right_hand_index_finger_proximal_motion_line = snnc_runtime::synapse::Delay::new();
        self
            .c179_reflexes_contact_right_hand_middle_finger_proximal_motion_reflexes_contact_right_hand_middle_finger_proximal_motion_line = snnc_runtime::synapse::Delay::new();
        self
            .c191_reflexes_contact_right_hand_middle_finger_distal_motion_reflexes_contact_right_hand_middle_finger_distal_motion_line = snnc_runtime::synapse::Delay::new();
        self.lp0_u = [0.0; 38];
        self.lp0_x = [0.0; 38];
        self.lp1_u = [0.0; 4];
        self.lp1_x = [0.0; 4];
        self.lp2_u = [0.0; 14];
        self.lp2_x = [0.0; 14];
        self.lp3_u = [0.0; 291];
        self.lp3_x = [0.0; 291];
        self.lp4_u = [0.0; 14];
        self.lp4_x = [0.0; 14];
        self.lp5_u = [0.0; 5];
        self.lp5_x = [0.0; 5];
        self.lp6_u = [0.0; 10];
        self.lp6_x = [0.0; 10];
        self.e0_primitives_hand_cylinder_osc_osc_acc = [0.0; 7];
        self.e1_primitives_hand_cylinder_state_acc = [0.0; 7];
        self.e2_primitives_hand_pinch_osc_osc_acc = [0.0; 7];
        self.e3_primitives_hand_pinch_state_acc = [0.0; 7];
        self.e4_primitives_hand_sphere_osc_osc_acc = [0.0; 7];
        self.e5_primitives_hand_sphere_state_acc = [0.0; 7];
        self.e6_primitives_hand_rest_osc_osc_acc = [0.0; 7];
        self.e7_primitives_hand_rest_state_acc = [0.0; 7];
        self.e8_primitives_finger_thumb_error_acc = [0.0; 1];
        self.e9_primitives_finger_thumb_act_acc = [0.0; 3];
        self.e10_primitives_finger_thumb_opposition_error_acc = [0.0; 1];
        self.e11_primitives_finger_thumb_opposition_act_acc = [0.0; 3];
        self.e12_primitives_finger_index_error_acc = [0.0; 1];
        self.e13_primitives_finger_index_act_acc = [0.0; 4];
        self.e14_primitives_finger_middle_error_acc = [0.0; 1];
        self.e15_primitives_finger_middle_act_acc = [0.0; 4];
        self.e16_primitives_finger_ring_error_acc = [0.0; 1];
        self.e17_primitives_finger_ring_act_acc = [0.0; 3];
        self.e18_primitives_finger_pinky_error_acc = [0.0; 1];
        self.e19_primitives_finger_pinky_act_acc = [0.0; 3];
        self.e20_primitives_finger_finger_spread_error_acc = [0.0; 1];
        self.e21_primitives_finger_finger_spread_act_acc = [0.0; 3];
        self.e22_reflexes_opening_acc = [0.0; 12];
        self.e23_reflexes_contact_right_hand_thumb_flexion_motion_acc = [0.0; 3];
        self.e24_reflexes_contact_right_hand_thumb_flexion_inter_acc = [0.0; 1];
        self.e25_reflexes_contact_right_hand_thumb_flexion_speed_acc = [0.0; 1];
        self.e26_reflexes_contact_right_hand_index_finger_distal_motion_acc = [0.0; 3];
        self.e27_reflexes_contact_right_hand_index_finger_distal_inter_acc = [0.0; 1];
        self.e28_reflexes_contact_right_hand_index_finger_distal_speed_acc = [0.0; 1];
        self.e29_reflexes_contact_right_hand_index_finger_proximal_motion_acc = [0.0; 3];
        self.e30_reflexes_contact_right_hand_index_finger_proximal_inter_acc = [0.0; 1];
        self.e31_reflexes_contact_right_hand_index_finger_proximal_speed_acc = [0.0; 1];
        self.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_acc = [0.0; 3];
        self.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_acc = [0.0; 1];
        self.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_acc = [0.0; 1];
        self.e35_reflexes_contact_right_hand_middle_finger_distal_motion_acc = [0.0; 3];
        self.e36_reflexes_contact_right_hand_middle_finger_distal_inter_acc = [0.0; 1];
        self.e37_reflexes_contact_right_hand_middle_finger_distal_speed_acc = [0.0; 1];
        self.e38_reflexes_gate_right_hand_thumb_flexion_inhib_acc = [0.0; 1];
        self.e39_reflexes_control_right_hand_thumb_flexion_error_acc = [0.0; 3];
        self.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_acc = [0.0; 2];
        self.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_acc = [0.0; 2];
        self.e42_reflexes_control_right_hand_thumb_flexion_out_acc = [0.0; 1];
        self.e43_reflexes_gate_right_hand_index_finger_distal_inhib_acc = [0.0; 1];
        self.e44_reflexes_control_right_hand_index_finger_distal_error_acc = [0.0; 3];
        self.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_acc = [0.0; 2];
        self.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_acc = [0.0; 2];
        self.e47_reflexes_control_right_hand_index_finger_distal_out_acc = [0.0; 1];
        self.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_acc = [0.0; 1];
        self.e49_reflexes_control_right_hand_index_finger_proximal_error_acc = [0.0; 3];
        self.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_acc = [0.0; 2];
        self.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_acc = [0.0; 2];
        self.e52_reflexes_control_right_hand_index_finger_proximal_out_acc = [0.0; 1];
        self.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_acc = [0.0; 1];
        self.e54_reflexes_control_right_hand_middle_finger_proximal_error_acc = [0.0; 3];
        self.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_acc = [0.0; 2];
        self.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_acc = [0.0; 2];
        self.e57_reflexes_control_right_hand_middle_finger_proximal_out_acc = [0.0; 1];
        self.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_acc = [0.0; 1];
        self.e59_reflexes_control_right_hand_middle_finger_distal_error_acc = [0.0; 3];
        self.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_acc = [0.0; 2];
        self.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_acc = [0.0; 2];
        self.e62_reflexes_control_right_hand_middle_finger_distal_out_acc = [0.0; 1];
        self.n3_command_in = [0.0; 9];
        self.n4_primitives_hand_cylinder_start_in = [0.0; 1];
        self.n4_primitives_hand_cylinder_start_out = [0.0; 1];
        self.n5_primitives_hand_cylinder_opening_in = [0.0; 1];
        self.n5_primitives_hand_cylinder_opening_out = [0.0; 1];
        self.n6_primitives_hand_cylinder_osc_start_in = [0.0; 1];
        self.n6_primitives_hand_cylinder_osc_start_out = [0.0; 1];
        self.n7_primitives_hand_cylinder_osc_u_in = [0.0; 1];
        self.n7_primitives_hand_cylinder_osc_u_out = [0.0; 1];
        self.n8_primitives_hand_cylinder_osc_active_in = [0.0; 1];
        self.n8_primitives_hand_cylinder_osc_active_out = [0.0; 1];
        self.n9_primitives_hand_cylinder_osc_opening_in = [0.0; 1];
        self.n9_primitives_hand_cylinder_osc_opening_out = [0.0; 1];
        self.n10_primitives_hand_cylinder_osc_kick_in = [0.0; 1];
        self.n10_primitives_hand_cylinder_osc_kick_out = [0.0; 1];
        self.n11_primitives_hand_pinch_start_in = [0.0; 1];
        self.n11_primitives_hand_pinch_start_out = [0.0; 1];
        self.n12_primitives_hand_pinch_opening_in = [0.0; 1];
        self.n12_primitives_hand_pinch_opening_out = [0.0; 1];
        self.n13_primitives_hand_pinch_osc_start_in = [0.0; 1];
        self.n13_primitives_hand_pinch_osc_start_out = [0.0; 1];
        self.n14_primitives_hand_pinch_osc_u_in = [0.0; 1];
        self.n14_primitives_hand_pinch_osc_u_out = [0.0; 1];
        self.n15_primitives_hand_pinch_osc_active_in = [0.0; 1];
        self.n15_primitives_hand_pinch_osc_active_out = [0.0; 1];
        self.n16_primitives_hand_pinch_osc_opening_in = [0.0; 1];
        self.n16_primitives_hand_pinch_osc_opening_out = [0.0; 1];
        self.n17_primitives_hand_pinch_osc_kick_in = [0.0; 1];
        self.n17_primitives_hand_pinch_osc_kick_out = [0.0; 1];
        self.n18_primitives_hand_sphere_start_in = [0.0; 1];
        self.n18_primitives_hand_sphere_start_out = [0.0; 1];
        self.n19_primitives_hand_sphere_opening_in = [0.0; 1];
        self.n19_primitives_hand_sphere_opening_out = [0.0; 1];
        self.n20_primitives_hand_sphere_osc_start_in = [0.0; 1];
        self.n20_primitives_hand_sphere_osc_start_out = [0.0; 1];
        self.n21_primitives_hand_sphere_osc_u_in = [0.0; 1];
        self.n21_primitives_hand_sphere_osc_u_out = [0.0; 1];
        self.n22_primitives_hand_sphere_osc_active_in = [0.0; 1];
        self.n22_primitives_hand_sphere_osc_active_out = [0.0; 1];
        self.n23_primitives_hand_sphere_osc_opening_in = [0.0; 1];
        self.n23_primitives_hand_sphere_osc_opening_out = [0.0; 1];
        self.n24_primitives_hand_sphere_osc_kick_in = [0.0; 1];
        self.n24_primitives_hand_sphere_osc_kick_out = [0.0; 1];
        self.n25_primitives_hand_rest_start_in = [0.0; 1];
        self.n25_primitives_hand_rest_start_out = [0.0; 1];
        self.n26_primitives_hand_rest_opening_in = [0.0; 1];
        self.n26_primitives_hand_rest_opening_out = [0.0; 1];
        self.n27_primitives_hand_rest_osc_start_in = [0.0; 1];
        self.n27_primitives_hand_rest_osc_start_out = [0.0; 1];
        self.n28_primitives_hand_rest_osc_u_in = [0.0; 1];
        self.n28_primitives_hand_rest_osc_u_out = [0.0; 1];
        self.n29_primitives_hand_rest_osc_active_in = [0.0; 1];
        self.n29_primitives_hand_rest_osc_active_out = [0.0; 1];
        self.n30_primitives_hand_rest_osc_opening_in = [0.0; 1];
        self.n30_primitives_hand_rest_osc_opening_out = [0.0; 1];
        self.n31_primitives_hand_rest_osc_kick_in = [0.0; 1];
        self.n31_primitives_hand_rest_osc_kick_out = [0.0; 1];
        self.n32_primitives_finger_thumb_u_in = [0.0; 1];
        self.n32_primitives_finger_thumb_u_out = [0.0; 1];
        self.n33_primitives_finger_thumb_inhibit_in = [0.0; 1];
        self.n33_primitives_finger_thumb_inhibit_out = [0.0; 1];
        self.n34_primitives_finger_thumb_open_in = [0.0; 1];
        self.n34_primitives_finger_thumb_open_out = [0.0; 1];
        self.n35_primitives_finger_thumb_opposition_u_in = [0.0; 1];
        self.n35_primitives_finger_thumb_opposition_u_out = [0.0; 1];
        self.n36_primitives_finger_thumb_opposition_inhibit_in = [0.0; 1];
        self.n36_primitives_finger_thumb_opposition_inhibit_out = [0.0; 1];
        self.n37_primitives_finger_thumb_opposition_open_in = [0.0; 1];
        self.n37_primitives_finger_thumb_opposition_open_out = [0.0; 1];
        self.n38_primitives_finger_index_u_in = [0.0; 1];
        self.n38_primitives_finger_index_u_out = [0.0; 1];
        self.n39_primitives_finger_index_inhibit_in = [0.0; 1];
        self.n39_primitives_finger_index_inhibit_out = [0.0; 1];
        self.n40_primitives_finger_index_open_in = [0.0; 1];
        self.n40_primitives_finger_index_open_out = [0.0; 1];
        self.n41_primitives_finger_middle_u_in = [0.0; 1];
        self.n41_primitives_finger_middle_u_out = [0.0; 1];
        self.n42_primitives_finger_middle_inhibit_in = [0.0; 1];
        self.n42_primitives_finger_middle_inhibit_out = [0.0; 1];
        self.n43_primitives_finger_middle_open_in = [0.0; 1];
        self.n43_primitives_finger_middle_open_out = [0.0; 1];
        self.n44_primitives_finger_ring_u_in = [0.0; 1];
        self.n44_primitives_finger_ring_u_out = [0.0; 1];
        self.n45_primitives_finger_ring_inhibit_in = [0.0; 1];
        self.n45_primitives_finger_ring_inhibit_out = [0.0; 1];
        self.n46_primitives_finger_ring_open_in = [0.0; 1];
        self.n46_primitives_finger_ring_open_out = [0.0; 1];
        self.n47_primitives_finger_pinky_u_in = [0.0; 1];
        self.n47_primitives_finger_pinky_u_out = [0.0; 1];
        self.n48_primitives_finger_pinky_inhibit_in = [0.0; 1];
        self.n48_primitives_finger_pinky_inhibit_out = [0.0; 1];
        self.n49_primitives_finger_pinky_open_in = [0.0; 1];
        self.n49_primitives_finger_pinky_open_out = [0.0; 1];
        self.n50_primitives_finger_finger_spread_u_in = [0.0; 1];
        self.n50_primitives_finger_finger_spread_u_out = [0.0; 1];
        self.n51_primitives_finger_finger_spread_inhibit_in = [0.0; 1];
        self.n51_primitives_finger_finger_spread_inhibit_out = [0.0; 1];
        self.n52_primitives_finger_finger_spread_open_in = [0.0; 1];
        self.n52_primitives_finger_finger_spread_open_out = [0.0; 1];
        self.n53_reflexes_contact_right_hand_thumb_flexion_position_in = [0.0; 1];
        self.n53_reflexes_contact_right_hand_thumb_flexion_position_out = [0.0; 1];
        self.n54_reflexes_contact_right_hand_thumb_flexion_effort_in = [0.0; 1];
        self.n54_reflexes_contact_right_hand_thumb_flexion_effort_out = [0.0; 1];
        self.n55_reflexes_contact_right_hand_thumb_flexion_release_in = [0.0; 1];
        self.n55_reflexes_contact_right_hand_thumb_flexion_release_out = [0.0; 1];
        self.n56_reflexes_contact_right_hand_thumb_flexion_contact_in = [0.0; 1];
        self.n56_reflexes_contact_right_hand_thumb_flexion_contact_out = [0.0; 1];
        self.n57_reflexes_contact_right_hand_thumb_flexion_one_in = [0.0; 0];
        self.n57_reflexes_contact_right_hand_thumb_flexion_one_out = [0.0; 1];
        self.n58_reflexes_contact_right_hand_index_finger_distal_position_in = [0.0; 1];
        self.n58_reflexes_contact_right_hand_index_finger_distal_position_out = [0.0; 1];
        self.n59_reflexes_contact_right_hand_index_finger_distal_effort_in = [0.0; 1];
        self.n59_reflexes_contact_right_hand_index_finger_distal_effort_out = [0.0; 1];
        self.n60_reflexes_contact_right_hand_index_finger_distal_release_in = [0.0; 1];
        self.n60_reflexes_contact_right_hand_index_finger_distal_release_out = [0.0; 1];
        self.n61_reflexes_contact_right_hand_index_finger_distal_contact_in = [0.0; 1];
        self.n61_reflexes_contact_right_hand_index_finger_distal_contact_out = [0.0; 1];
        self.n62_reflexes_contact_right_hand_index_finger_distal_one_in = [0.0; 0];
        self.n62_reflexes_contact_right_hand_index_finger_distal_one_out = [0.0; 1];
        self.n63_reflexes_contact_right_hand_index_finger_proximal_position_in = [0.0; 1];
        self.n63_reflexes_contact_right_hand_index_finger_proximal_position_out = [0.0; 1];
        self.n64_reflexes_contact_right_hand_index_finger_proximal_effort_in = [0.0; 1];
        self.n64_reflexes_contact_right_hand_index_finger_proximal_effort_out = [0.0; 1];
        self.n65_reflexes_contact_right_hand_index_finger_proximal_release_in = [0.0; 1];
        self.n65_reflexes_contact_right_hand_index_finger_proximal_release_out = [0.0; 1];
        self.n66_reflexes_contact_right_hand_index_finger_proximal_contact_in = [0.0; 1];
        self.n66_reflexes_contact_right_hand_index_finger_proximal_contact_out = [0.0; 1];
        self.n67_reflexes_contact_right_hand_index_finger_proximal_one_in = [0.0; 0];
        self.n67_reflexes_contact_right_hand_index_finger_proximal_one_out = [0.0; 1];
        self.n68_reflexes_contact_right_hand_middle_finger_proximal_position_in = [0.0; 1];
        self.n68_reflexes_contact_right_hand_middle_finger_proximal_position_out = [0.0; 1];
        self.n69_reflexes_contact_right_hand_middle_finger_proximal_effort_in = [0.0; 1];
        self.n69_reflexes_contact_right_hand_middle_finger_proximal_effort_out = [0.0; 1];
        self.n70_reflexes_contact_right_hand_middle_finger_proximal_release_in = [0.0; 1];
        self.n70_reflexes_contact_right_hand_middle_finger_proximal_release_out = [0.0; 1];
        self.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_in = [0.0; 1];
        self.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out = [0.0; 1];
        self.n72_reflexes_contact_right_hand_middle_finger_proximal_one_in = [0.0; 0];
        self.n72_reflexes_contact_right_hand_middle_finger_proximal_one_out = [0.0; 1];
        self.n73_reflexes_contact_right_hand_middle_finger_distal_position_in = [0.0; 1];
        self.n73_reflexes_contact_right_hand_middle_finger_distal_position_out = [0.0; 1];
        self.n74_reflexes_contact_right_hand_middle_finger_distal_effort_in = [0.0; 1];
        self.n74_reflexes_contact_right_hand_middle_finger_distal_effort_out = [0.0; 1];
        self.n75_reflexes_contact_right_hand_middle_finger_distal_release_in = [0.0; 1];
        self.n75_reflexes_contact_right_hand_middle_finger_distal_release_out = [0.0; 1];
        self.n76_reflexes_contact_right_hand_middle_finger_distal_contact_in = [0.0; 1];
        self.n76_reflexes_contact_right_hand_middle_finger_distal_contact_out = [0.0; 1];
        self.n77_reflexes_contact_right_hand_middle_finger_distal_one_in = [0.0; 0];
        self.n77_reflexes_contact_right_hand_middle_finger_distal_one_out = [0.0; 1];
        self.n78_reflexes_gate_right_hand_thumb_flexion_contact_in = [0.0; 1];
        self.n78_reflexes_gate_right_hand_thumb_flexion_contact_out = [0.0; 1];
        self.n79_reflexes_gate_right_hand_thumb_flexion_gate_in = [0.0; 1];
        self.n79_reflexes_gate_right_hand_thumb_flexion_gate_out = [0.0; 1];
        self.n80_reflexes_gate_right_hand_thumb_flexion_tonic_in = [0.0; 0];
        self.n80_reflexes_gate_right_hand_thumb_flexion_tonic_out = [0.0; 1];
        self.n81_reflexes_control_right_hand_thumb_flexion_target_in = [0.0; 1];
        self.n81_reflexes_control_right_hand_thumb_flexion_target_out = [0.0; 1];
        self.n82_reflexes_control_right_hand_thumb_flexion_effort_in = [0.0; 1];
        self.n82_reflexes_control_right_hand_thumb_flexion_effort_out = [0.0; 1];
        self.n83_reflexes_control_right_hand_thumb_flexion_inhibit_in = [0.0; 1];
        self.n83_reflexes_control_right_hand_thumb_flexion_inhibit_out = [0.0; 1];
        self.n84_reflexes_control_right_hand_thumb_flexion_y_in = [0.0; 1];
        self.n84_reflexes_control_right_hand_thumb_flexion_y_out = [0.0; 1];
        self.n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_in = [0.0; 1];
        self.n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_out = [0.0; 1];
        self.n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_in = [0.0; 1];
        self.n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_out = [0.0; 1];
        self.n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_in = [0.0; 1];
        self.n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_out = [0.0; 1];
        self.n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_in = [0.0; 1];
        self.n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_out = [0.0; 1];
        self.n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_in = [0.0; 1];
        self.n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_out = [0.0; 1];
        self.n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_in = [0.0; 1];
        self.n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_out = [0.0; 1];
        self.n91_reflexes_target_right_hand_thumb_flexion_in = [0.0; 0];
        self.n91_reflexes_target_right_hand_thumb_flexion_out = [0.0; 1];
        self.n92_reflexes_gate_right_hand_index_finger_distal_contact_in = [0.0; 1];
        self.n92_reflexes_gate_right_hand_index_finger_distal_contact_out = [0.0; 1];
        self.n93_reflexes_gate_right_hand_index_finger_distal_gate_in = [0.0; 1];
        self.n93_reflexes_gate_right_hand_index_finger_distal_gate_out = [0.0; 1];
        self.n94_reflexes_gate_right_hand_index_finger_distal_tonic_in = [0.0; 0];
        self.n94_reflexes_gate_right_hand_index_finger_distal_tonic_out = [0.0; 1];
        self.n95_reflexes_control_right_hand_index_finger_distal_target_in = [0.0; 1];
        self.n95_reflexes_control_right_hand_index_finger_distal_target_out = [0.0; 1];
        self.n96_reflexes_control_right_hand_index_finger_distal_effort_in = [0.0; 1];
        self.n96_reflexes_control_right_hand_index_finger_distal_effort_out = [0.0; 1];
        self.n97_reflexes_control_right_hand_index_finger_distal_inhibit_in = [0.0; 1];
        self.n97_reflexes_control_right_hand_index_finger_distal_inhibit_out = [0.0; 1];
        self.n98_reflexes_control_right_hand_index_finger_distal_y_in = [0.0; 1];
        self.n98_reflexes_control_right_hand_index_finger_distal_y_out = [0.0; 1];
        self.n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_in = [0.0; 1];
        self.n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_out = [0.0; 1];
        self.n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_in = [0.0; 1];
        self.n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_out = [0.0; 1];
        self.n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_in = [0.0; 1];
        self.n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_out = [0.0; 1];
        self.n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_in = [0.0; 1];
        self.n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_out = [0.0; 1];
        self.n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_in = [0.0; 1];
        self.n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_out = [0.0; 1];
        self.n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_in = [0.0; 1];
        self.n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_out = [0.0; 1];
        self.n105_reflexes_target_right_hand_index_finger_distal_in = [0.0; 0];
        self.n105_reflexes_target_right_hand_index_finger_distal_out = [0.0; 1];
        self.n106_reflexes_gate_right_hand_index_finger_proximal_contact_in = [0.0; 1];
        self.n106_reflexes_gate_right_hand_index_finger_proximal_contact_out = [0.0; 1];
        self.n107_reflexes_gate_right_hand_index_finger_proximal_gate_in = [0.0; 1];
        self.n107_reflexes_gate_right_hand_index_finger_proximal_gate_out = [0.0; 1];
        self.n108_reflexes_gate_right_hand_index_finger_proximal_tonic_in = [0.0; 0];
        self.n108_reflexes_gate_right_hand_index_finger_proximal_tonic_out = [0.0; 1];
        self.n109_reflexes_control_right_hand_index_finger_proximal_target_in = [0.0; 1];
        self.n109_reflexes_control_right_hand_index_finger_proximal_target_out = [0.0; 1];
        self.n110_reflexes_control_right_hand_index_finger_proximal_effort_in = [0.0; 1];
        self.n110_reflexes_control_right_hand_index_finger_proximal_effort_out = [0.0; 1];
        self.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_in = [0.0; 1];
        self.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out = [0.0; 1];
        self.n112_reflexes_control_right_hand_index_finger_proximal_y_in = [0.0; 1];
        self.n112_reflexes_control_right_hand_index_finger_proximal_y_out = [0.0; 1];
        self.n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_in = [0.0; 1];
        self.n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_out = [0.0; 1];
        self.n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_in = [0.0; 1];
        self.n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_out = [0.0; 1];
        self.n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_in = [0.0; 1];
        self.n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_out = [0.0; 1];
        self.n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_in = [0.0; 1];
        self.n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_out = [0.0; 1];
        self.n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_in = [0.0; 1];
        self.n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_out = [0.0; 1];
        self.n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_in = [0.0; 1];
        self.n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_out = [0.0; 1];
        self.n119_reflexes_target_right_hand_index_finger_proximal_in = [0.0; 0];
        self.n119_reflexes_target_right_hand_index_finger_proximal_out = [0.0; 1];
        self.n120_reflexes_gate_right_hand_middle_finger_proximal_contact_in = [0.0; 1];
        self.n120_reflexes_gate_right_hand_middle_finger_proximal_contact_out = [0.0; 1];
        self.n121_reflexes_gate_right_hand_middle_finger_proximal_gate_in = [0.0; 1];
        self.n121_reflexes_gate_right_hand_middle_finger_proximal_gate_out = [0.0; 1];
        self.n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_in = [0.0; 0];
        self.n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_out = [0.0; 1];
        self.n123_reflexes_control_right_hand_middle_finger_proximal_target_in = [0.0; 1];
        self.n123_reflexes_control_right_hand_middle_finger_proximal_target_out = [0.0; 1];
        self.n124_reflexes_control_right_hand_middle_finger_proximal_effort_in = [0.0; 1];
        self.n124_reflexes_control_right_hand_middle_finger_proximal_effort_out = [0.0; 1];
        self.n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_in = [0.0; 1];
        self.n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out = [0.0; 1];
        self.n126_reflexes_control_right_hand_middle_finger_proximal_y_in = [0.0; 1];
        self.n126_reflexes_control_right_hand_middle_finger_proximal_y_out = [0.0; 1];
        self.n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_in = [0.0; 1];
        self.n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_out = [0.0; 1];
        self.n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_in = [0.0; 1];
        self.n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_out = [0.0; 1];
        self.n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_in = [0.0; 1];
        self.n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_out = [0.0; 1];
        self.n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_in = [0.0; 1];
        self.n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_out = [0.0; 1];
        self.n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_in = [0.0; 1];
        self.n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_out = [0.0; 1];
        self.n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_in = [0.0; 1];
        self.n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_out = [0.0; 1];
        self.n133_reflexes_target_right_hand_middle_finger_proximal_in = [0.0; 0];
        self.n133_reflexes_target_right_hand_middle_finger_proximal_out = [0.0; 1];
        self.n134_reflexes_gate_right_hand_middle_finger_distal_contact_in = [0.0; 1];
        self.n134_reflexes_gate_right_hand_middle_finger_distal_contact_out = [0.0; 1];
        self.n135_reflexes_gate_right_hand_middle_finger_distal_gate_in = [0.0; 1];
        self.n135_reflexes_gate_right_hand_middle_finger_distal_gate_out = [0.0; 1];
        self.n136_reflexes_gate_right_hand_middle_finger_distal_tonic_in = [0.0; 0];
        self.n136_reflexes_gate_right_hand_middle_finger_distal_tonic_out = [0.0; 1];
        self.n137_reflexes_control_right_hand_middle_finger_distal_target_in = [0.0; 1];
        self.n137_reflexes_control_right_hand_middle_finger_distal_target_out = [0.0; 1];
        self.n138_reflexes_control_right_hand_middle_finger_distal_effort_in = [0.0; 1];
        self.n138_reflexes_control_right_hand_middle_finger_distal_effort_out = [0.0; 1];
        self.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_in = [0.0; 1];
        self.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out = [0.0; 1];
        self.n140_reflexes_control_right_hand_middle_finger_distal_y_in = [0.0; 1];
        self.n140_reflexes_control_right_hand_middle_finger_distal_y_out = [0.0; 1];
        self.n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_in = [0.0; 1];
        self.n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_out = [0.0; 1];
        self.n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_in = [0.0; 1];
        self.n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_out = [0.0; 1];
        self.n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_in = [0.0; 1];
        self.n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_out = [0.0; 1];
        self.n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_in = [0.0; 1];
        self.n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_out = [0.0; 1];
        self.n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_in = [0.0; 1];
        self.n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_out = [0.0; 1];
        self.n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_in = [0.0; 1];
        self.n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_out = [0.0; 1];
        self.n147_reflexes_target_right_hand_middle_finger_distal_in = [0.0; 0];
        self.n147_reflexes_target_right_hand_middle_finger_distal_out = [0.0; 1];
        self.e0_primitives_hand_cylinder_osc_osc_in = [0.0; 2];
        self.e0_primitives_hand_cylinder_osc_osc_v = *E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_V0;
        self.e0_primitives_hand_cylinder_osc_osc_r = [0; 200];
        self.e0_primitives_hand_cylinder_osc_osc_p = [0.0; 200];
        self.e0_primitives_hand_cylinder_osc_osc_spk = snnc_runtime::Spikes::new();
        self.e1_primitives_hand_cylinder_state_in = [0.0; 2];
        self.e1_primitives_hand_cylinder_state_v = *E1_PRIMITIVES_HAND_CYLINDER_STATE_V0;
        self.e1_primitives_hand_cylinder_state_r = [0; 200];
        self.e1_primitives_hand_cylinder_state_p = [0.0; 200];
        self.e1_primitives_hand_cylinder_state_spk = snnc_runtime::Spikes::new();
        self.e2_primitives_hand_pinch_osc_osc_in = [0.0; 2];
        self.e2_primitives_hand_pinch_osc_osc_v = *E2_PRIMITIVES_HAND_PINCH_OSC_OSC_V0;
        self.e2_primitives_hand_pinch_osc_osc_r = [0; 200];
        self.e2_primitives_hand_pinch_osc_osc_p = [0.0; 200];
        self.e2_primitives_hand_pinch_osc_osc_spk = snnc_runtime::Spikes::new();
        self.e3_primitives_hand_pinch_state_in = [0.0; 2];
        self.e3_primitives_hand_pinch_state_v = *E3_PRIMITIVES_HAND_PINCH_STATE_V0;
        self.e3_primitives_hand_pinch_state_r = [0; 200];
        self.e3_primitives_hand_pinch_state_p = [0.0; 200];
        self.e3_primitives_hand_pinch_state_spk = snnc_runtime::Spikes::new();
        self.e4_primitives_hand_sphere_osc_osc_in = [0.0; 2];
        self.e4_primitives_hand_sphere_osc_osc_v = *E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_V0;
        self.e4_primitives_hand_sphere_osc_osc_r = [0; 200];
        self.e4_primitives_hand_sphere_osc_osc_p = [0.0; 200];
        self.e4_primitives_hand_sphere_osc_osc_spk = snnc_runtime::Spikes::new();
        self.e5_primitives_hand_sphere_state_in = [0.0; 2];
        self.e5_primitives_hand_sphere_state_v = *E5_PRIMITIVES_HAND_SPHERE_STATE_V0;
        self.e5_primitives_hand_sphere_state_r = [0; 200];
        self.e5_primitives_hand_sphere_state_p = [0.0; 200];
        self.e5_primitives_hand_sphere_state_spk = snnc_runtime::Spikes::new();
        self.e6_primitives_hand_rest_osc_osc_in = [0.0; 2];
        self.e6_primitives_hand_rest_osc_osc_v = *E6_PRIMITIVES_HAND_REST_OSC_OSC_V0;
        self.e6_primitives_hand_rest_osc_osc_r = [0; 200];
        self.e6_primitives_hand_rest_osc_osc_p = [0.0; 200];
        self.e6_primitives_hand_rest_osc_osc_spk = snnc_runtime::Spikes::new();
        self.e7_primitives_hand_rest_state_in = [0.0; 2];
        self.e7_primitives_hand_rest_state_v = *E7_PRIMITIVES_HAND_REST_STATE_V0;
        self.e7_primitives_hand_rest_state_r = [0; 200];
        self.e7_primitives_hand_rest_state_p = [0.0; 200];
        self.e7_primitives_hand_rest_state_spk = snnc_runtime::Spikes::new();
        self.e8_primitives_finger_thumb_error_in = [0.0; 1];
        self.e8_primitives_finger_thumb_error_v = *E8_PRIMITIVES_FINGER_THUMB_ERROR_V0;
        self.e8_primitives_finger_thumb_error_r = [0; 200];
        self.e8_primitives_finger_thumb_error_p = [0.0; 200];
        self.e8_primitives_finger_thumb_error_spk = snnc_runtime::Spikes::new();
        self.e9_primitives_finger_thumb_act_in = [0.0; 1];
        self.e9_primitives_finger_thumb_act_v = *E9_PRIMITIVES_FINGER_THUMB_ACT_V0;
        self.e9_primitives_finger_thumb_act_r = [0; 200];
        self.e9_primitives_finger_thumb_act_p = [0.0; 200];
        self.e9_primitives_finger_thumb_act_spk = snnc_runtime::Spikes::new();
        self.e10_primitives_finger_thumb_opposition_error_in = [0.0; 1];
        self.e10_primitives_finger_thumb_opposition_error_v = *E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_V0;
        self.e10_primitives_finger_thumb_opposition_error_r = [0; 200];
        self.e10_primitives_finger_thumb_opposition_error_p = [0.0; 200];
        self.e10_primitives_finger_thumb_opposition_error_spk = snnc_runtime::Spikes::new();
        self.e11_primitives_finger_thumb_opposition_act_in = [0.0; 1];
        self.e11_primitives_finger_thumb_opposition_act_v = *E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_V0;
        self.e11_primitives_finger_thumb_opposition_act_r = [0; 200];
        self.e11_primitives_finger_thumb_opposition_act_p = [0.0; 200];
        self.e11_primitives_finger_thumb_opposition_act_spk = snnc_runtime::Spikes::new();
        self.e12_primitives_finger_index_error_in = [0.0; 1];
        self.e12_primitives_finger_index_error_v = *E12_PRIMITIVES_FINGER_INDEX_ERROR_V0;
        self.e12_primitives_finger_index_error_r = [0; 200];
        self.e12_primitives_finger_index_error_p = [0.0; 200];
        self.e12_primitives_finger_index_error_spk = snnc_runtime::Spikes::new();
        self.e13_primitives_finger_index_act_in = [0.0; 1];
        self.e13_primitives_finger_index_act_v = *E13_PRIMITIVES_FINGER_INDEX_ACT_V0;
        self.e13_primitives_finger_index_act_r = [0; 200];
        self.e13_primitives_finger_index_act_p = [0.0; 200];
        self.e13_primitives_finger_index_act_spk = snnc_runtime::Spikes::new();
        self.e14_primitives_finger_middle_error_in = [0.0; 1];
        self.e14_primitives_finger_middle_error_v = *E14_PRIMITIVES_FINGER_MIDDLE_ERROR_V0;
        self.e14_primitives_finger_middle_error_r = [0; 200];
        self.e14_primitives_finger_middle_error_p = [0.0; 200];
        self.e14_primitives_finger_middle_error_spk = snnc_runtime::Spikes::new();
        self.e15_primitives_finger_middle_act_in = [0.0; 1];
        self.e15_primitives_finger_middle_act_v = *E15_PRIMITIVES_FINGER_MIDDLE_ACT_V0;
        self.e15_primitives_finger_middle_act_r = [0; 200];
        self.e15_primitives_finger_middle_act_p = [0.0; 200];
        self.e15_primitives_finger_middle_act_spk = snnc_runtime::Spikes::new();
        self.e16_primitives_finger_ring_error_in = [0.0; 1];
        self.e16_primitives_finger_ring_error_v = *E16_PRIMITIVES_FINGER_RING_ERROR_V0;
        self.e16_primitives_finger_ring_error_r = [0; 200];
        self.e16_primitives_finger_ring_error_p = [0.0; 200];
        self.e16_primitives_finger_ring_error_spk = snnc_runtime::Spikes::new();
        self.e17_primitives_finger_ring_act_in = [0.0; 1];
        self.e17_primitives_finger_ring_act_v = *E17_PRIMITIVES_FINGER_RING_ACT_V0;
        self.e17_primitives_finger_ring_act_r = [0; 200];
        self.e17_primitives_finger_ring_act_p = [0.0; 200];
        self.e17_primitives_finger_ring_act_spk = snnc_runtime::Spikes::new();
        self.e18_primitives_finger_pinky_error_in = [0.0; 1];
        self.e18_primitives_finger_pinky_error_v = *E18_PRIMITIVES_FINGER_PINKY_ERROR_V0;
        self.e18_primitives_finger_pinky_error_r = [0; 200];
        self.e18_primitives_finger_pinky_error_p = [0.0; 200];
        self.e18_primitives_finger_pinky_error_spk = snnc_runtime::Spikes::new();
        self.e19_primitives_finger_pinky_act_in = [0.0; 1];
        self.e19_primitives_finger_pinky_act_v = *E19_PRIMITIVES_FINGER_PINKY_ACT_V0;
        self.e19_primitives_finger_pinky_act_r = [0; 200];
        self.e19_primitives_finger_pinky_act_p = [0.0; 200];
        self.e19_primitives_finger_pinky_act_spk = snnc_runtime::Spikes::new();
        self.e20_primitives_finger_finger_spread_error_in = [0.0; 1];
        self.e20_primitives_finger_finger_spread_error_v = *E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_V0;
        self.e20_primitives_finger_finger_spread_error_r = [0; 200];
        self.e20_primitives_finger_finger_spread_error_p = [0.0; 200];
        self.e20_primitives_finger_finger_spread_error_spk = snnc_runtime::Spikes::new();
        self.e21_primitives_finger_finger_spread_act_in = [0.0; 1];
        self.e21_primitives_finger_finger_spread_act_v = *E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_V0;
        self.e21_primitives_finger_finger_spread_act_r = [0; 200];
        self.e21_primitives_finger_finger_spread_act_p = [0.0; 200];
        self.e21_primitives_finger_finger_spread_act_spk = snnc_runtime::Spikes::new();
        self.e22_reflexes_opening_in = [0.0; 1];
        self.e22_reflexes_opening_v = *E22_REFLEXES_OPENING_V0;
        self.e22_reflexes_opening_r = [0; 350];
        self.e22_reflexes_opening_p = [0.0; 350];
        self.e22_reflexes_opening_spk = snnc_runtime::Spikes::new();
        self.e23_reflexes_contact_right_hand_thumb_flexion_motion_in = [0.0; 2];
        self.e23_reflexes_contact_right_hand_thumb_flexion_motion_v = *E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_V0;
        self.e23_reflexes_contact_right_hand_thumb_flexion_motion_r = [0; 400];
        self.e23_reflexes_contact_right_hand_thumb_flexion_motion_p = [0.0; 400];
        self.e23_reflexes_contact_right_hand_thumb_flexion_motion_spk = snnc_runtime::Spikes::new();
        self.e24_reflexes_contact_right_hand_thumb_flexion_inter_in = [0.0; 1];
        self.e24_reflexes_contact_right_hand_thumb_flexion_inter_v = *E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_V0;
        self.e24_reflexes_contact_right_hand_thumb_flexion_inter_r = [0; 200];
        self.e24_reflexes_contact_right_hand_thumb_flexion_inter_p = [0.0; 200];
        self.e24_reflexes_contact_right_hand_thumb_flexion_inter_spk = snnc_runtime::Spikes::new();
        self.e25_reflexes_contact_right_hand_thumb_flexion_speed_in = [0.0; 1];
        self.e25_reflexes_contact_right_hand_thumb_flexion_speed_v = *E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_V0;
        self.e25_reflexes_contact_right_hand_thumb_flexion_speed_r = [0; 100];
        self.e25_reflexes_contact_right_hand_thumb_flexion_speed_p = [0.0; 100];
        self.e25_reflexes_contact_right_hand_thumb_flexion_speed_spk = snnc_runtime::Spikes::new();
        self.e26_reflexes_contact_right_hand_index_finger_distal_motion_in = [0.0; 2];
        self.e26_reflexes_contact_right_hand_index_finger_distal_motion_v = *E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_V0;
        self.e26_reflexes_contact_right_hand_index_finger_distal_motion_r = [0; 400];
        self.e26_reflexes_contact_right_hand_index_finger_distal_motion_p = [0.0; 400];
        self.e26_reflexes_contact_right_hand_index_finger_distal_motion_spk = snnc_runtime::Spikes::new();
        self.e27_reflexes_contact_right_hand_index_finger_distal_inter_in = [0.0; 1];
        self.e27_reflexes_contact_right_hand_index_finger_distal_inter_v = *E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_V0;
        self.e27_reflexes_contact_right_hand_index_finger_distal_inter_r = [0; 200];
        self.e27_reflexes_contact_right_hand_index_finger_distal_inter_p = [0.0; 200];
        self.e27_reflexes_contact_right_hand_index_finger_distal_inter_spk = snnc_runtime::Spikes::new();
        self.e28_reflexes_contact_right_hand_index_finger_distal_speed_in = [0.0; 1];
        self.e28_reflexes_contact_right_hand_index_finger_distal_speed_v = *E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_V0;
        self.e28_reflexes_contact_right_hand_index_finger_distal_speed_r = [0; 100];
        self.e28_reflexes_contact_right_hand_index_finger_distal_speed_p = [0.0; 100];
        self.e28_reflexes_contact_right_hand_index_finger_distal_speed_spk = snnc_runtime::Spikes::new();
        self.e29_reflexes_contact_right_hand_index_finger_proximal_motion_in = [0.0; 2];
        self.e29_reflexes_contact_right_hand_index_finger_proximal_motion_v = *E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_V0;
        self.e29_reflexes_contact_right_hand_index_finger_proximal_motion_r = [0; 400];
        self.e29_reflexes_contact_right_hand_index_finger_proximal_motion_p = [0.0; 400];
        self.e29_reflexes_contact_right_hand_index_finger_proximal_motion_spk = snnc_runtime::Spikes::new();
        self.e30_reflexes_contact_right_hand_index_finger_proximal_inter_in = [0.0; 1];
        self.e30_reflexes_contact_right_hand_index_finger_proximal_inter_v = *E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_V0;
        self.e30_reflexes_contact_right_hand_index_finger_proximal_inter_r = [0; 200];
        self.e30_reflexes_contact_right_hand_index_finger_proximal_inter_p = [0.0; 200];
        self.e30_reflexes_contact_right_hand_index_finger_proximal_inter_spk = snnc_runtime::Spikes::new();
        self.e31_reflexes_contact_right_hand_index_finger_proximal_speed_in = [0.0; 1];
        self.e31_reflexes_contact_right_hand_index_finger_proximal_speed_v = *E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_V0;
        self.e31_reflexes_contact_right_hand_index_finger_proximal_speed_r = [0; 100];
        self.e31_reflexes_contact_right_hand_index_finger_proximal_speed_p = [0.0; 100];
        self.e31_reflexes_contact_right_hand_index_finger_proximal_speed_spk = snnc_runtime::Spikes::new();
        self.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_in = [0.0; 2];
        self.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_v = *E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_V0;
        self.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_r = [0; 400];
        self.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_p = [0.0; 400];
        self.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_spk = snnc_runtime::Spikes::new();
        self.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_in = [0.0; 1];
        self.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_v = *E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_V0;
        self.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_r = [0; 200];
        self.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_p = [0.0; 200];
        self.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_spk = snnc_runtime::Spikes::new();
        self.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_in = [0.0; 1];
        self.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_v = *E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_V0;
        self.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_r = [0; 100];
        self.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_p = [0.0; 100];
        self.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_spk = snnc_runtime::Spikes::new();
        self.e35_reflexes_contact_right_hand_middle_finger_distal_motion_in = [0.0; 2];
        self.e35_reflexes_contact_right_hand_middle_finger_distal_motion_v = *E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_V0;
        self.e35_reflexes_contact_right_hand_middle_finger_distal_motion_r = [0; 400];
        self.e35_reflexes_contact_right_hand_middle_finger_distal_motion_p = [0.0; 400];
        self.e35_reflexes_contact_right_hand_middle_finger_distal_motion_spk = snnc_runtime::Spikes::new();
        self.e36_reflexes_contact_right_hand_middle_finger_distal_inter_in = [0.0; 1];
        self.e36_reflexes_contact_right_hand_middle_finger_distal_inter_v = *E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_V0;
        self.e36_reflexes_contact_right_hand_middle_finger_distal_inter_r = [0; 200];
        self.e36_reflexes_contact_right_hand_middle_finger_distal_inter_p = [0.0; 200];
        self.e36_reflexes_contact_right_hand_middle_finger_distal_inter_spk = snnc_runtime::Spikes::new();
        self.e37_reflexes_contact_right_hand_middle_finger_distal_speed_in = [0.0; 1];
        self.e37_reflexes_contact_right_hand_middle_finger_distal_speed_v = *E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_V0;
        self.e37_reflexes_contact_right_hand_middle_finger_distal_speed_r = [0; 100];
        self.e37_reflexes_contact_right_hand_middle_finger_distal_speed_p = [0.0; 100];
        self.e37_reflexes_contact_right_hand_middle_finger_distal_speed_spk = snnc_runtime::Spikes::new();
        self.e38_reflexes_gate_right_hand_thumb_flexion_inhib_in = [0.0; 1];
        self.e38_reflexes_gate_right_hand_thumb_flexion_inhib_v = *E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_V0;
        self.e38_reflexes_gate_right_hand_thumb_flexion_inhib_r = [0; 200];
        self.e38_reflexes_gate_right_hand_thumb_flexion_inhib_p = [0.0; 200];
        self.e38_reflexes_gate_right_hand_thumb_flexion_inhib_spk = snnc_runtime::Spikes::new();
        self.e39_reflexes_control_right_hand_thumb_flexion_error_in = [0.0; 1];
        self.e39_reflexes_control_right_hand_thumb_flexion_error_v = *E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_V0;
        self.e39_reflexes_control_right_hand_thumb_flexion_error_r = [0; 500];
        self.e39_reflexes_control_right_hand_thumb_flexion_error_p = [0.0; 500];
        self.e39_reflexes_control_right_hand_thumb_flexion_error_spk = snnc_runtime::Spikes::new();
        self.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_in = [0.0; 1];
        self.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_v = *E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_V0;
        self.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_r = [0; 1000];
        self.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_p = [0.0; 1000];
        self.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_spk = snnc_runtime::Spikes::new();
        self.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_in = [0.0; 1];
        self.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_v = *E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_V0;
        self.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_r = [0; 1200];
        self.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_p = [0.0; 1200];
        self.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_spk = snnc_runtime::Spikes::new();
        self.e42_reflexes_control_right_hand_thumb_flexion_out_in = [0.0; 1];
        self.e42_reflexes_control_right_hand_thumb_flexion_out_v = *E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_V0;
        self.e42_reflexes_control_right_hand_thumb_flexion_out_r = [0; 470];
        self.e42_reflexes_control_right_hand_thumb_flexion_out_p = [0.0; 470];
        self.e42_reflexes_control_right_hand_thumb_flexion_out_spk = snnc_runtime::Spikes::new();
        self.e43_reflexes_gate_right_hand_index_finger_distal_inhib_in = [0.0; 1];
        self.e43_reflexes_gate_right_hand_index_finger_distal_inhib_v = *E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_V0;
        self.e43_reflexes_gate_right_hand_index_finger_distal_inhib_r = [0; 200];
        self.e43_reflexes_gate_right_hand_index_finger_distal_inhib_p = [0.0; 200];
        self.e43_reflexes_gate_right_hand_index_finger_distal_inhib_spk = snnc_runtime::Spikes::new();
        self.e44_reflexes_control_right_hand_index_finger_distal_error_in = [0.0; 1];
        self.e44_reflexes_control_right_hand_index_finger_distal_error_v = *E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_V0;
        self.e44_reflexes_control_right_hand_index_finger_distal_error_r = [0; 500];
        self.e44_reflexes_control_right_hand_index_finger_distal_error_p = [0.0; 500];
        self.e44_reflexes_control_right_hand_index_finger_distal_error_spk = snnc_runtime::Spikes::new();
        self.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_in = [0.0; 1];
        self.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_v = *E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_V0;
        self.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_r = [0; 1000];
        self.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_p = [0.0; 1000];
        self.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_spk = snnc_runtime::Spikes::new();
        self.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_in = [0.0; 1];
        self.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_v = *E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_V0;
        self.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_r = [0; 1200];
        self.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_p = [0.0; 1200];
        self.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_spk = snnc_runtime::Spikes::new();
        self.e47_reflexes_control_right_hand_index_finger_distal_out_in = [0.0; 1];
        self.e47_reflexes_control_right_hand_index_finger_distal_out_v = *E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_V0;
        self.e47_reflexes_control_right_hand_index_finger_distal_out_r = [0; 470];
        self.e47_reflexes_control_right_hand_index_finger_distal_out_p = [0.0; 470];
        self.e47_reflexes_control_right_hand_index_finger_distal_out_spk = snnc_runtime::Spikes::new();
        self.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_in = [0.0; 1];
        self.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_v = *E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_V0;
        self.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_r = [0; 200];
        self.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_p = [0.0; 200];
        self.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_spk = snnc_runtime::Spikes::new();
        self.e49_reflexes_control_right_hand_index_finger_proximal_error_in = [0.0; 1];
        self.e49_reflexes_control_right_hand_index_finger_proximal_error_v = *E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_V0;
        self.e49_reflexes_control_right_hand_index_finger_proximal_error_r = [0; 500];
        self.e49_reflexes_control_right_hand_index_finger_proximal_error_p = [0.0; 500];
        self.e49_reflexes_control_right_hand_index_finger_proximal_error_spk = snnc_runtime::Spikes::new();
        self.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_in = [0.0; 1];
        self.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_v = *E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_V0;
        self.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_r = [0; 1000];
        self.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_p = [0.0; 1000];
        self.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_spk = snnc_runtime::Spikes::new();
        self.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_in = [0.0; 1];
        self.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_v = *E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_V0;
        self.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_r = [0; 1200];
        self.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_p = [0.0; 1200];
        self.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_spk = snnc_runtime::Spikes::new();
        self.e52_reflexes_control_right_hand_index_finger_proximal_out_in = [0.0; 1];
        self.e52_reflexes_control_right_hand_index_finger_proximal_out_v = *E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_V0;
        self.e52_reflexes_control_right_hand_index_finger_proximal_out_r = [0; 470];
        self.e52_reflexes_control_right_hand_index_finger_proximal_out_p = [0.0; 470];
        self.e52_reflexes_control_right_hand_index_finger_proximal_out_spk = snnc_runtime::Spikes::new();
        self.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_in = [0.0; 1];
        self.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_v = *E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_V0;
        self.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_r = [0; 200];
        self.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_p = [0.0; 200];
        self.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_spk = snnc_runtime::Spikes::new();
        self.e54_reflexes_control_right_hand_middle_finger_proximal_error_in = [0.0; 1];
        self.e54_reflexes_control_right_hand_middle_finger_proximal_error_v = *E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_V0;
        self.e54_reflexes_control_right_hand_middle_finger_proximal_error_r = [0; 500];
        self.e54_reflexes_control_right_hand_middle_finger_proximal_error_p = [0.0; 500];
        self.e54_reflexes_control_right_hand_middle_finger_proximal_error_spk = snnc_runtime::Spikes::new();
        self.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_in = [0.0; 1];
        self.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_v = *E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_V0;
        self.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_r = [0; 1000];
        self.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_p = [0.0; 1000];
        self.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_spk = snnc_runtime::Spikes::new();
        self.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_in = [0.0; 1];
        self.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_v = *E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_V0;
        self.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_r = [0; 1200];
        self.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_p = [0.0; 1200];
        self.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_spk = snnc_runtime::Spikes::new();
        self.e57_reflexes_control_right_hand_middle_finger_proximal_out_in = [0.0; 1];
        self.e57_reflexes_control_right_hand_middle_finger_proximal_out_v = *E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_V0;
        self.e57_reflexes_control_right_hand_middle_finger_proximal_out_r = [0; 470];
        self.e57_reflexes_control_right_hand_middle_finger_proximal_out_p = [0.0; 470];
        self.e57_reflexes_control_right_hand_middle_finger_proximal_out_spk = snnc_runtime::Spikes::new();
        self.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_in = [0.0; 1];
        self.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_v = *E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_V0;
        self.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_r = [0; 200];
        self.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_p = [0.0; 200];
        self.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_spk = snnc_runtime::Spikes::new();
        self.e59_reflexes_control_right_hand_middle_finger_distal_error_in = [0.0; 1];
        self.e59_reflexes_control_right_hand_middle_finger_distal_error_v = *E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_V0;
        self.e59_reflexes_control_right_hand_middle_finger_distal_error_r = [0; 500];
        self.e59_reflexes_control_right_hand_middle_finger_distal_error_p = [0.0; 500];
        self.e59_reflexes_control_right_hand_middle_finger_distal_error_spk = snnc_runtime::Spikes::new();
        self.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_in = [0.0; 1];
        self.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_v = *E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_V0;
        self.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_r = [0; 1000];
        self.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_p = [0.0; 1000];
        self.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_spk = snnc_runtime::Spikes::new();
        self.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_in = [0.0; 1];
        self.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_v = *E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_V0;
        self.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_r = [0; 1200];
        self.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_p = [0.0; 1200];
        self.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_spk = snnc_runtime::Spikes::new();
        self.e62_reflexes_control_right_hand_middle_finger_distal_out_in = [0.0; 1];
        self.e62_reflexes_control_right_hand_middle_finger_distal_out_v = *E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_V0;
        self.e62_reflexes_control_right_hand_middle_finger_distal_out_r = [0; 470];
        self.e62_reflexes_control_right_hand_middle_finger_distal_out_p = [0.0; 470];
        self.e62_reflexes_control_right_hand_middle_finger_distal_out_spk = snnc_runtime::Spikes::new();
        self.probe0_contact_right_hand_thumb_flexion = [0.0; 1];
        self.probe0_x = [0.0; 1];
        self.probe1_correction_y_right_hand_thumb_flexion = [0.0; 1];
        self.probe1_x = [0.0; 1];
        self.probe2_contact_right_hand_index_finger_distal = [0.0; 1];
        self.probe2_x = [0.0; 1];
        self.probe3_correction_y_right_hand_index_finger_distal = [0.0; 1];
        self.probe3_x = [0.0; 1];
        self.probe4_contact_right_hand_index_finger_proximal = [0.0; 1];
        self.probe4_x = [0.0; 1];
        self.probe5_correction_y_right_hand_index_finger_proximal = [0.0; 1];
        self.probe5_x = [0.0; 1];
        self.probe6_contact_right_hand_middle_finger_proximal = [0.0; 1];
        self.probe6_x = [0.0; 1];
        self.probe7_correction_y_right_hand_middle_finger_proximal = [0.0; 1];
        self.probe7_x = [0.0; 1];
        self.probe8_contact_right_hand_middle_finger_distal = [0.0; 1];
        self.probe8_x = [0.0; 1];
        self.probe9_correction_y_right_hand_middle_finger_distal = [0.0; 1];
        self.probe9_x = [0.0; 1];
        self.probe10_activation = [0.0; 4];
        self.probe11_commands = [0.0; 9];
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
                    .chain(self.probe0_contact_right_hand_thumb_flexion.iter())
                    .chain(self.probe1_correction_y_right_hand_thumb_flexion.iter())
                    .chain(self.probe2_contact_right_hand_index_finger_distal.iter())
                    .chain(
                        self.probe3_correction_y_right_hand_index_finger_distal.iter(),
                    )
                    .chain(self.probe4_contact_right_hand_index_finger_proximal.iter())
                    .chain(
                        self.probe5_correction_y_right_hand_index_finger_proximal.iter(),
                    )
                    .chain(self.probe6_contact_right_hand_middle_finger_proximal.iter())
                    .chain(
                        self.probe7_correction_y_right_hand_middle_finger_proximal.iter(),
                    )
                    .chain(self.probe8_contact_right_hand_middle_finger_distal.iter())
                    .chain(
                        self.probe9_correction_y_right_hand_middle_finger_distal.iter(),
                    )
                    .chain(self.probe10_activation.iter())
                    .chain(self.probe11_commands.iter()),
            )
        {
            *o = snnc_runtime::Real::to_f64(*v);
        }
    }
    /// Probe `contact[Right_Hand_Thumb_Flexion]` (Value of `reflexes.contact[Right_Hand_Thumb_Flexion].contact`) this step.
    pub fn probe_contact_right_hand_thumb_flexion(&self) -> &[F; 1] {
        &self.probe0_contact_right_hand_thumb_flexion
    }
    /// Probe `correction_y[Right_Hand_Thumb_Flexion]` (Value of `reflexes.control[Right_Hand_Thumb_Flexion].y`) this step.
    pub fn probe_correction_y_right_hand_thumb_flexion(&self) -> &[F; 1] {
        &self.probe1_correction_y_right_hand_thumb_flexion
    }
    /// Probe `contact[Right_Hand_Index_Finger_Distal]` (Value of `reflexes.contact[Right_Hand_Index_Finger_Distal].contact`) this step.
    pub fn probe_contact_right_hand_index_finger_distal(&self) -> &[F; 1] {
        &self.probe2_contact_right_hand_index_finger_distal
    }
    /// Probe `correction_y[Right_Hand_Index_Finger_Distal]` (Value of `reflexes.control[Right_Hand_Index_Finger_Distal].y`) this step.
    pub fn probe_correction_y_right_hand_index_finger_distal(&self) -> &[F; 1] {
        &self.probe3_correction_y_right_hand_index_finger_distal
    }
    /// Probe `contact[Right_Hand_Index_Finger_Proximal]` (Value of `reflexes.contact[Right_Hand_Index_Finger_Proximal].contact`) this step.
    pub fn probe_contact_right_hand_index_finger_proximal(&self) -> &[F; 1] {
        &self.probe4_contact_right_hand_index_finger_proximal
    }
    /// Probe `correction_y[Right_Hand_Index_Finger_Proximal]` (Value of `reflexes.control[Right_Hand_Index_Finger_Proximal].y`) this step.
    pub fn probe_correction_y_right_hand_index_finger_proximal(&self) -> &[F; 1] {
        &self.probe5_correction_y_right_hand_index_finger_proximal
    }
    /// Probe `contact[Right_Hand_Middle_Finger_Proximal]` (Value of `reflexes.contact[Right_Hand_Middle_Finger_Proximal].contact`) this step.
    pub fn probe_contact_right_hand_middle_finger_proximal(&self) -> &[F; 1] {
        &self.probe6_contact_right_hand_middle_finger_proximal
    }
    /// Probe `correction_y[Right_Hand_Middle_Finger_Proximal]` (Value of `reflexes.control[Right_Hand_Middle_Finger_Proximal].y`) this step.
    pub fn probe_correction_y_right_hand_middle_finger_proximal(&self) -> &[F; 1] {
        &self.probe7_correction_y_right_hand_middle_finger_proximal
    }
    /// Probe `contact[Right_Hand_Middle_Finger_Distal]` (Value of `reflexes.contact[Right_Hand_Middle_Finger_Distal].contact`) this step.
    pub fn probe_contact_right_hand_middle_finger_distal(&self) -> &[F; 1] {
        &self.probe8_contact_right_hand_middle_finger_distal
    }
    /// Probe `correction_y[Right_Hand_Middle_Finger_Distal]` (Value of `reflexes.control[Right_Hand_Middle_Finger_Distal].y`) this step.
    pub fn probe_correction_y_right_hand_middle_finger_distal(&self) -> &[F; 1] {
        &self.probe9_correction_y_right_hand_middle_finger_distal
    }
    /// Probe `activation` (Value of `activate`) this step.
    pub fn probe_activation(&self) -> &[F; 4] {
        &self.probe10_activation
    }
    /// Probe `commands` (Value of `command`) this step.
    pub fn probe_commands(&self) -> &[F; 9] {
        &self.probe11_commands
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
    // activate (node)
    {
        {
            let pre: [F; 1] = [net.inputs.activate[0]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C12_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[9 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.activate[1]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C25_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[19 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.activate[2]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C38_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[29 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.activate[3]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C51_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[39 + r] = acc[r];
            }
        }
    }
    // position (node)
    {
        {
            let pre: [F; 1] = [net.inputs.position[0]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C150_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[116 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.position[2]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C162_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[129 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.position[3]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C174_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[142 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.position[5]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C186_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[155 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.position[4]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C198_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[168 + r] = acc[r];
            }
        }
    }
    // effort (node)
    {
        {
            let pre: [F; 1] = [net.inputs.effort[0]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C151_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[117 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[2]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C163_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[130 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[3]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C175_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[143 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[5]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C187_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[156 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[4]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C199_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[169 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[0]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C227_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[193 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[2]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C256_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[217 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[3]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C285_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[241 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[5]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C314_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[265 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = [net.inputs.effort[4]];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C343_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[289 + r] = acc[r];
            }
        }
    }
    // command (node)
    {
        net.n3_command_in = [0.0; 9];
        net.n3_command_in[0] += net.lp4_x[0];
        net.n3_command_in[1] += net.lp4_x[1];
        net.n3_command_in[2] += net.lp4_x[2];
        net.n3_command_in[3] += net.lp4_x[3];
        net.n3_command_in[4] += net.lp4_x[4];
        net.n3_command_in[5] += net.lp4_x[5];
        net.n3_command_in[6] += net.lp4_x[6];
        net.n3_command_in[7] += net.lp4_x[7];
        net.n3_command_in[8] += net.lp4_x[8];
        net.n3_command_in[0] += net.lp4_x[9];
        net.n3_command_in[2] += net.lp4_x[10];
        net.n3_command_in[3] += net.lp4_x[11];
        net.n3_command_in[5] += net.lp4_x[12];
        net.n3_command_in[4] += net.lp4_x[13];
        net.outputs.command = net.n3_command_in;
    }
    // primitives.hand[cylinder].start (node)
    {
        net.n4_primitives_hand_cylinder_start_in = [0.0; 1];
        for r in 0..1 {
            net.n4_primitives_hand_cylinder_start_in[r] += net.lp3_x[9 + r];
        }
        net.n4_primitives_hand_cylinder_start_out = net
            .n4_primitives_hand_cylinder_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n4_primitives_hand_cylinder_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C8_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[3 + r] = acc[r];
            }
        }
    }
    // primitives.hand[cylinder].opening (node)
    {
        net.n5_primitives_hand_cylinder_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n5_primitives_hand_cylinder_opening_in[r] += net.lp3_x[8 + r];
        }
        net.n5_primitives_hand_cylinder_opening_out = net
            .n5_primitives_hand_cylinder_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n5_primitives_hand_cylinder_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C131_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[96 + r] = acc[r];
            }
        }
    }
    // primitives.hand[cylinder].osc.start (node)
    {
        net.n6_primitives_hand_cylinder_osc_start_in = [0.0; 1];
        for r in 0..1 {
            net.n6_primitives_hand_cylinder_osc_start_in[r] += net.lp3_x[3 + r];
        }
        net.n6_primitives_hand_cylinder_osc_start_out = net
            .n6_primitives_hand_cylinder_osc_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n6_primitives_hand_cylinder_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C2_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp1_u[r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n6_primitives_hand_cylinder_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C3_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[r] = acc[r];
            }
        }
    }
    // primitives.hand[cylinder].osc.u (node)
    {
        net.n7_primitives_hand_cylinder_osc_u_in = [0.0; 1];
        for r in 0..1 {
            net.n7_primitives_hand_cylinder_osc_u_in[r] += net.lp3_x[r];
        }
        net.n7_primitives_hand_cylinder_osc_u_out = net
            .n7_primitives_hand_cylinder_osc_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n7_primitives_hand_cylinder_osc_u_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C9_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[4 + r] = acc[r];
            }
        }
    }
    // primitives.hand[cylinder].osc.active (node)
    {
        net.n8_primitives_hand_cylinder_osc_active_in = [0.0; 1];
        for r in 0..1 {
            net.n8_primitives_hand_cylinder_osc_active_in[r] += net.lp3_x[1 + r];
        }
        net.n8_primitives_hand_cylinder_osc_active_out = net
            .n8_primitives_hand_cylinder_osc_active_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n8_primitives_hand_cylinder_osc_active_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C10_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[6 + r] = acc[r];
            }
        }
    }
    // primitives.hand[cylinder].osc.opening (node)
    {
        net.n9_primitives_hand_cylinder_osc_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n9_primitives_hand_cylinder_osc_opening_in[r] += net.lp3_x[2 + r];
        }
        net.n9_primitives_hand_cylinder_osc_opening_out = net
            .n9_primitives_hand_cylinder_osc_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n9_primitives_hand_cylinder_osc_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C11_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[8 + r] = acc[r];
            }
        }
    }
    // primitives.hand[cylinder].osc.kick (node)
    {
        net.n10_primitives_hand_cylinder_osc_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n10_primitives_hand_cylinder_osc_kick_in[r] += net.lp1_x[r];
        }
        for r in 0..1 {
            net.n10_primitives_hand_cylinder_osc_kick_in[r] += net.lp2_x[r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n10_primitives_hand_cylinder_osc_kick_in[i],
        ));
        net.n10_primitives_hand_cylinder_osc_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n10_primitives_hand_cylinder_osc_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C4_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp0_u[4 + r] = acc[r];
            }
        }
    }
    // primitives.hand[pinch].start (node)
    {
        net.n11_primitives_hand_pinch_start_in = [0.0; 1];
        for r in 0..1 {
            net.n11_primitives_hand_pinch_start_in[r] += net.lp3_x[19 + r];
        }
        net.n11_primitives_hand_pinch_start_out = net.n11_primitives_hand_pinch_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n11_primitives_hand_pinch_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C21_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[13 + r] = acc[r];
            }
        }
    }
    // primitives.hand[pinch].opening (node)
    {
        net.n12_primitives_hand_pinch_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n12_primitives_hand_pinch_opening_in[r] += net.lp3_x[18 + r];
        }
        net.n12_primitives_hand_pinch_opening_out = net
            .n12_primitives_hand_pinch_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n12_primitives_hand_pinch_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C132_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[97 + r] = acc[r];
            }
        }
    }
    // primitives.hand[pinch].osc.start (node)
    {
        net.n13_primitives_hand_pinch_osc_start_in = [0.0; 1];
        for r in 0..1 {
            net.n13_primitives_hand_pinch_osc_start_in[r] += net.lp3_x[13 + r];
        }
        net.n13_primitives_hand_pinch_osc_start_out = net
            .n13_primitives_hand_pinch_osc_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n13_primitives_hand_pinch_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C15_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp1_u[1 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n13_primitives_hand_pinch_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C16_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[1 + r] = acc[r];
            }
        }
    }
    // primitives.hand[pinch].osc.u (node)
    {
        net.n14_primitives_hand_pinch_osc_u_in = [0.0; 1];
        for r in 0..1 {
            net.n14_primitives_hand_pinch_osc_u_in[r] += net.lp3_x[10 + r];
        }
        net.n14_primitives_hand_pinch_osc_u_out = net.n14_primitives_hand_pinch_osc_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n14_primitives_hand_pinch_osc_u_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C22_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[14 + r] = acc[r];
            }
        }
    }
    // primitives.hand[pinch].osc.active (node)
    {
        net.n15_primitives_hand_pinch_osc_active_in = [0.0; 1];
        for r in 0..1 {
            net.n15_primitives_hand_pinch_osc_active_in[r] += net.lp3_x[11 + r];
        }
        net.n15_primitives_hand_pinch_osc_active_out = net
            .n15_primitives_hand_pinch_osc_active_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n15_primitives_hand_pinch_osc_active_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C23_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[16 + r] = acc[r];
            }
        }
    }
    // primitives.hand[pinch].osc.opening (node)
    {
        net.n16_primitives_hand_pinch_osc_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n16_primitives_hand_pinch_osc_opening_in[r] += net.lp3_x[12 + r];
        }
        net.n16_primitives_hand_pinch_osc_opening_out = net
            .n16_primitives_hand_pinch_osc_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n16_primitives_hand_pinch_osc_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C24_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[18 + r] = acc[r];
            }
        }
    }
    // primitives.hand[pinch].osc.kick (node)
    {
        net.n17_primitives_hand_pinch_osc_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n17_primitives_hand_pinch_osc_kick_in[r] += net.lp1_x[1 + r];
        }
        for r in 0..1 {
            net.n17_primitives_hand_pinch_osc_kick_in[r] += net.lp2_x[1 + r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n17_primitives_hand_pinch_osc_kick_in[i],
        ));
        net.n17_primitives_hand_pinch_osc_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n17_primitives_hand_pinch_osc_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C17_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp0_u[10 + r] = acc[r];
            }
        }
    }
    // primitives.hand[sphere].start (node)
    {
        net.n18_primitives_hand_sphere_start_in = [0.0; 1];
        for r in 0..1 {
            net.n18_primitives_hand_sphere_start_in[r] += net.lp3_x[29 + r];
        }
        net.n18_primitives_hand_sphere_start_out = net
            .n18_primitives_hand_sphere_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n18_primitives_hand_sphere_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C34_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[23 + r] = acc[r];
            }
        }
    }
    // primitives.hand[sphere].opening (node)
    {
        net.n19_primitives_hand_sphere_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n19_primitives_hand_sphere_opening_in[r] += net.lp3_x[28 + r];
        }
        net.n19_primitives_hand_sphere_opening_out = net
            .n19_primitives_hand_sphere_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n19_primitives_hand_sphere_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C133_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[98 + r] = acc[r];
            }
        }
    }
    // primitives.hand[sphere].osc.start (node)
    {
        net.n20_primitives_hand_sphere_osc_start_in = [0.0; 1];
        for r in 0..1 {
            net.n20_primitives_hand_sphere_osc_start_in[r] += net.lp3_x[23 + r];
        }
        net.n20_primitives_hand_sphere_osc_start_out = net
            .n20_primitives_hand_sphere_osc_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n20_primitives_hand_sphere_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C28_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp1_u[2 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n20_primitives_hand_sphere_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C29_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[2 + r] = acc[r];
            }
        }
    }
    // primitives.hand[sphere].osc.u (node)
    {
        net.n21_primitives_hand_sphere_osc_u_in = [0.0; 1];
        for r in 0..1 {
            net.n21_primitives_hand_sphere_osc_u_in[r] += net.lp3_x[20 + r];
        }
        net.n21_primitives_hand_sphere_osc_u_out = net
            .n21_primitives_hand_sphere_osc_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n21_primitives_hand_sphere_osc_u_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C35_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[24 + r] = acc[r];
            }
        }
    }
    // primitives.hand[sphere].osc.active (node)
    {
        net.n22_primitives_hand_sphere_osc_active_in = [0.0; 1];
        for r in 0..1 {
            net.n22_primitives_hand_sphere_osc_active_in[r] += net.lp3_x[21 + r];
        }
        net.n22_primitives_hand_sphere_osc_active_out = net
            .n22_primitives_hand_sphere_osc_active_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n22_primitives_hand_sphere_osc_active_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C36_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[26 + r] = acc[r];
            }
        }
    }
    // primitives.hand[sphere].osc.opening (node)
    {
        net.n23_primitives_hand_sphere_osc_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n23_primitives_hand_sphere_osc_opening_in[r] += net.lp3_x[22 + r];
        }
        net.n23_primitives_hand_sphere_osc_opening_out = net
            .n23_primitives_hand_sphere_osc_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n23_primitives_hand_sphere_osc_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C37_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[28 + r] = acc[r];
            }
        }
    }
    // primitives.hand[sphere].osc.kick (node)
    {
        net.n24_primitives_hand_sphere_osc_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n24_primitives_hand_sphere_osc_kick_in[r] += net.lp1_x[2 + r];
        }
        for r in 0..1 {
            net.n24_primitives_hand_sphere_osc_kick_in[r] += net.lp2_x[2 + r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n24_primitives_hand_sphere_osc_kick_in[i],
        ));
        net.n24_primitives_hand_sphere_osc_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n24_primitives_hand_sphere_osc_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C30_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp0_u[16 + r] = acc[r];
            }
        }
    }
    // primitives.hand[rest].start (node)
    {
        net.n25_primitives_hand_rest_start_in = [0.0; 1];
        for r in 0..1 {
            net.n25_primitives_hand_rest_start_in[r] += net.lp3_x[39 + r];
        }
        net.n25_primitives_hand_rest_start_out = net.n25_primitives_hand_rest_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n25_primitives_hand_rest_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C47_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[33 + r] = acc[r];
            }
        }
    }
    // primitives.hand[rest].opening (node)
    {
        net.n26_primitives_hand_rest_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n26_primitives_hand_rest_opening_in[r] += net.lp3_x[38 + r];
        }
        net.n26_primitives_hand_rest_opening_out = net
            .n26_primitives_hand_rest_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n26_primitives_hand_rest_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C134_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[99 + r] = acc[r];
            }
        }
    }
    // primitives.hand[rest].osc.start (node)
    {
        net.n27_primitives_hand_rest_osc_start_in = [0.0; 1];
        for r in 0..1 {
            net.n27_primitives_hand_rest_osc_start_in[r] += net.lp3_x[33 + r];
        }
        net.n27_primitives_hand_rest_osc_start_out = net
            .n27_primitives_hand_rest_osc_start_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n27_primitives_hand_rest_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C41_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp1_u[3 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n27_primitives_hand_rest_osc_start_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C42_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[3 + r] = acc[r];
            }
        }
    }
    // primitives.hand[rest].osc.u (node)
    {
        net.n28_primitives_hand_rest_osc_u_in = [0.0; 1];
        for r in 0..1 {
            net.n28_primitives_hand_rest_osc_u_in[r] += net.lp3_x[30 + r];
        }
        net.n28_primitives_hand_rest_osc_u_out = net.n28_primitives_hand_rest_osc_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n28_primitives_hand_rest_osc_u_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C48_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[34 + r] = acc[r];
            }
        }
    }
    // primitives.hand[rest].osc.active (node)
    {
        net.n29_primitives_hand_rest_osc_active_in = [0.0; 1];
        for r in 0..1 {
            net.n29_primitives_hand_rest_osc_active_in[r] += net.lp3_x[31 + r];
        }
        net.n29_primitives_hand_rest_osc_active_out = net
            .n29_primitives_hand_rest_osc_active_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n29_primitives_hand_rest_osc_active_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C49_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[36 + r] = acc[r];
            }
        }
    }
    // primitives.hand[rest].osc.opening (node)
    {
        net.n30_primitives_hand_rest_osc_opening_in = [0.0; 1];
        for r in 0..1 {
            net.n30_primitives_hand_rest_osc_opening_in[r] += net.lp3_x[32 + r];
        }
        net.n30_primitives_hand_rest_osc_opening_out = net
            .n30_primitives_hand_rest_osc_opening_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n30_primitives_hand_rest_osc_opening_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C50_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[38 + r] = acc[r];
            }
        }
    }
    // primitives.hand[rest].osc.kick (node)
    {
        net.n31_primitives_hand_rest_osc_kick_in = [0.0; 1];
        for r in 0..1 {
            net.n31_primitives_hand_rest_osc_kick_in[r] += net.lp1_x[3 + r];
        }
        for r in 0..1 {
            net.n31_primitives_hand_rest_osc_kick_in[r] += net.lp2_x[3 + r];
        }
        let x: [f64; 1] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n31_primitives_hand_rest_osc_kick_in[i],
        ));
        net.n31_primitives_hand_rest_osc_kick_out[0] = <F as snnc_runtime::Real>::from_f64(
            f64::max(f64::max(f64::NEG_INFINITY, x[0]), 0.0f64),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n31_primitives_hand_rest_osc_kick_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C43_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp0_u[22 + r] = acc[r];
            }
        }
    }
    // primitives.finger[thumb].u (node)
    {
        net.n32_primitives_finger_thumb_u_in = [0.0; 1];
        for r in 0..1 {
            net.n32_primitives_finger_thumb_u_in[r] += net.lp3_x[44 + r];
        }
        for r in 0..1 {
            net.n32_primitives_finger_thumb_u_in[r] += net.lp3_x[45 + r];
        }
        for r in 0..1 {
            net.n32_primitives_finger_thumb_u_in[r] += net.lp3_x[46 + r];
        }
        for r in 0..1 {
            net.n32_primitives_finger_thumb_u_in[r] += net.lp3_x[47 + r];
        }
        net.n32_primitives_finger_thumb_u_out = net.n32_primitives_finger_thumb_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n32_primitives_finger_thumb_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C52_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[40 + r] = acc[r];
            }
        }
    }
    // primitives.finger[thumb].inhibit (node)
    {
        net.n33_primitives_finger_thumb_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n33_primitives_finger_thumb_inhibit_in[r] += net.lp3_x[119 + r];
        }
        net.n33_primitives_finger_thumb_inhibit_out = net
            .n33_primitives_finger_thumb_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n33_primitives_finger_thumb_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C56_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[42 + r] = acc[r];
            }
        }
    }
    // primitives.finger[thumb].open (node)
    {
        net.n34_primitives_finger_thumb_open_in = [0.0; 1];
        for r in 0..1 {
            net.n34_primitives_finger_thumb_open_in[r] += net.lp3_x[100 + r];
        }
        net.n34_primitives_finger_thumb_open_out = net
            .n34_primitives_finger_thumb_open_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n34_primitives_finger_thumb_open_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C57_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[43 + r] = acc[r];
            }
        }
    }
    // primitives.finger[thumb_opposition].u (node)
    {
        net.n35_primitives_finger_thumb_opposition_u_in = [0.0; 1];
        for r in 0..1 {
            net.n35_primitives_finger_thumb_opposition_u_in[r] += net.lp3_x[52 + r];
        }
        for r in 0..1 {
            net.n35_primitives_finger_thumb_opposition_u_in[r] += net.lp3_x[53 + r];
        }
        for r in 0..1 {
            net.n35_primitives_finger_thumb_opposition_u_in[r] += net.lp3_x[54 + r];
        }
        for r in 0..1 {
            net.n35_primitives_finger_thumb_opposition_u_in[r] += net.lp3_x[55 + r];
        }
        net.n35_primitives_finger_thumb_opposition_u_out = net
            .n35_primitives_finger_thumb_opposition_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n35_primitives_finger_thumb_opposition_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C62_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[48 + r] = acc[r];
            }
        }
    }
    // primitives.finger[thumb_opposition].inhibit (node)
    {
        net.n36_primitives_finger_thumb_opposition_inhibit_in = [0.0; 1];
        net.n36_primitives_finger_thumb_opposition_inhibit_out = net
            .n36_primitives_finger_thumb_opposition_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n36_primitives_finger_thumb_opposition_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C66_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[50 + r] = acc[r];
            }
        }
    }
    // primitives.finger[thumb_opposition].open (node)
    {
        net.n37_primitives_finger_thumb_opposition_open_in = [0.0; 1];
        for r in 0..1 {
            net.n37_primitives_finger_thumb_opposition_open_in[r] += net.lp3_x[101 + r];
        }
        net.n37_primitives_finger_thumb_opposition_open_out = net
            .n37_primitives_finger_thumb_opposition_open_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n37_primitives_finger_thumb_opposition_open_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C67_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[51 + r] = acc[r];
            }
        }
    }
    // primitives.finger[index].u (node)
    {
        net.n38_primitives_finger_index_u_in = [0.0; 1];
        for r in 0..1 {
            net.n38_primitives_finger_index_u_in[r] += net.lp3_x[60 + r];
        }
        for r in 0..1 {
            net.n38_primitives_finger_index_u_in[r] += net.lp3_x[61 + r];
        }
        for r in 0..1 {
            net.n38_primitives_finger_index_u_in[r] += net.lp3_x[62 + r];
        }
        for r in 0..1 {
            net.n38_primitives_finger_index_u_in[r] += net.lp3_x[63 + r];
        }
        net.n38_primitives_finger_index_u_out = net.n38_primitives_finger_index_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n38_primitives_finger_index_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C72_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[56 + r] = acc[r];
            }
        }
    }
    // primitives.finger[index].inhibit (node)
    {
        net.n39_primitives_finger_index_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n39_primitives_finger_index_inhibit_in[r] += net.lp3_x[132 + r];
        }
        for r in 0..1 {
            net.n39_primitives_finger_index_inhibit_in[r] += net.lp3_x[145 + r];
        }
        net.n39_primitives_finger_index_inhibit_out = net
            .n39_primitives_finger_index_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n39_primitives_finger_index_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C76_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[58 + r] = acc[r];
            }
        }
    }
    // primitives.finger[index].open (node)
    {
        net.n40_primitives_finger_index_open_in = [0.0; 1];
        for r in 0..1 {
            net.n40_primitives_finger_index_open_in[r] += net.lp3_x[102 + r];
        }
        net.n40_primitives_finger_index_open_out = net
            .n40_primitives_finger_index_open_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n40_primitives_finger_index_open_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C77_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[59 + r] = acc[r];
            }
        }
    }
    // primitives.finger[middle].u (node)
    {
        net.n41_primitives_finger_middle_u_in = [0.0; 1];
        for r in 0..1 {
            net.n41_primitives_finger_middle_u_in[r] += net.lp3_x[68 + r];
        }
        for r in 0..1 {
            net.n41_primitives_finger_middle_u_in[r] += net.lp3_x[69 + r];
        }
        for r in 0..1 {
            net.n41_primitives_finger_middle_u_in[r] += net.lp3_x[70 + r];
        }
        for r in 0..1 {
            net.n41_primitives_finger_middle_u_in[r] += net.lp3_x[71 + r];
        }
        net.n41_primitives_finger_middle_u_out = net.n41_primitives_finger_middle_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n41_primitives_finger_middle_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C82_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[64 + r] = acc[r];
            }
        }
    }
    // primitives.finger[middle].inhibit (node)
    {
        net.n42_primitives_finger_middle_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n42_primitives_finger_middle_inhibit_in[r] += net.lp3_x[158 + r];
        }
        for r in 0..1 {
            net.n42_primitives_finger_middle_inhibit_in[r] += net.lp3_x[171 + r];
        }
        net.n42_primitives_finger_middle_inhibit_out = net
            .n42_primitives_finger_middle_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n42_primitives_finger_middle_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C86_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[66 + r] = acc[r];
            }
        }
    }
    // primitives.finger[middle].open (node)
    {
        net.n43_primitives_finger_middle_open_in = [0.0; 1];
        for r in 0..1 {
            net.n43_primitives_finger_middle_open_in[r] += net.lp3_x[103 + r];
        }
        net.n43_primitives_finger_middle_open_out = net
            .n43_primitives_finger_middle_open_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n43_primitives_finger_middle_open_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C87_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[67 + r] = acc[r];
            }
        }
    }
    // primitives.finger[ring].u (node)
    {
        net.n44_primitives_finger_ring_u_in = [0.0; 1];
        for r in 0..1 {
            net.n44_primitives_finger_ring_u_in[r] += net.lp3_x[76 + r];
        }
        for r in 0..1 {
            net.n44_primitives_finger_ring_u_in[r] += net.lp3_x[77 + r];
        }
        for r in 0..1 {
            net.n44_primitives_finger_ring_u_in[r] += net.lp3_x[78 + r];
        }
        for r in 0..1 {
            net.n44_primitives_finger_ring_u_in[r] += net.lp3_x[79 + r];
        }
        net.n44_primitives_finger_ring_u_out = net.n44_primitives_finger_ring_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n44_primitives_finger_ring_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C92_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[72 + r] = acc[r];
            }
        }
    }
    // primitives.finger[ring].inhibit (node)
    {
        net.n45_primitives_finger_ring_inhibit_in = [0.0; 1];
        net.n45_primitives_finger_ring_inhibit_out = net
            .n45_primitives_finger_ring_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n45_primitives_finger_ring_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C96_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[74 + r] = acc[r];
            }
        }
    }
    // primitives.finger[ring].open (node)
    {
        net.n46_primitives_finger_ring_open_in = [0.0; 1];
        for r in 0..1 {
            net.n46_primitives_finger_ring_open_in[r] += net.lp3_x[104 + r];
        }
        net.n46_primitives_finger_ring_open_out = net.n46_primitives_finger_ring_open_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n46_primitives_finger_ring_open_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C97_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[75 + r] = acc[r];
            }
        }
    }
    // primitives.finger[pinky].u (node)
    {
        net.n47_primitives_finger_pinky_u_in = [0.0; 1];
        for r in 0..1 {
            net.n47_primitives_finger_pinky_u_in[r] += net.lp3_x[84 + r];
        }
        for r in 0..1 {
            net.n47_primitives_finger_pinky_u_in[r] += net.lp3_x[85 + r];
        }
        for r in 0..1 {
            net.n47_primitives_finger_pinky_u_in[r] += net.lp3_x[86 + r];
        }
        for r in 0..1 {
            net.n47_primitives_finger_pinky_u_in[r] += net.lp3_x[87 + r];
        }
        net.n47_primitives_finger_pinky_u_out = net.n47_primitives_finger_pinky_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n47_primitives_finger_pinky_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C102_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[80 + r] = acc[r];
            }
        }
    }
    // primitives.finger[pinky].inhibit (node)
    {
        net.n48_primitives_finger_pinky_inhibit_in = [0.0; 1];
        net.n48_primitives_finger_pinky_inhibit_out = net
            .n48_primitives_finger_pinky_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n48_primitives_finger_pinky_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C106_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[82 + r] = acc[r];
            }
        }
    }
    // primitives.finger[pinky].open (node)
    {
        net.n49_primitives_finger_pinky_open_in = [0.0; 1];
        for r in 0..1 {
            net.n49_primitives_finger_pinky_open_in[r] += net.lp3_x[105 + r];
        }
        net.n49_primitives_finger_pinky_open_out = net
            .n49_primitives_finger_pinky_open_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n49_primitives_finger_pinky_open_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C107_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[83 + r] = acc[r];
            }
        }
    }
    // primitives.finger[finger_spread].u (node)
    {
        net.n50_primitives_finger_finger_spread_u_in = [0.0; 1];
        for r in 0..1 {
            net.n50_primitives_finger_finger_spread_u_in[r] += net.lp3_x[92 + r];
        }
        for r in 0..1 {
            net.n50_primitives_finger_finger_spread_u_in[r] += net.lp3_x[93 + r];
        }
        for r in 0..1 {
            net.n50_primitives_finger_finger_spread_u_in[r] += net.lp3_x[94 + r];
        }
        for r in 0..1 {
            net.n50_primitives_finger_finger_spread_u_in[r] += net.lp3_x[95 + r];
        }
        net.n50_primitives_finger_finger_spread_u_out = net
            .n50_primitives_finger_finger_spread_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n50_primitives_finger_finger_spread_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C112_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[88 + r] = acc[r];
            }
        }
    }
    // primitives.finger[finger_spread].inhibit (node)
    {
        net.n51_primitives_finger_finger_spread_inhibit_in = [0.0; 1];
        net.n51_primitives_finger_finger_spread_inhibit_out = net
            .n51_primitives_finger_finger_spread_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n51_primitives_finger_finger_spread_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C116_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[90 + r] = acc[r];
            }
        }
    }
    // primitives.finger[finger_spread].open (node)
    {
        net.n52_primitives_finger_finger_spread_open_in = [0.0; 1];
        for r in 0..1 {
            net.n52_primitives_finger_finger_spread_open_in[r] += net.lp3_x[106 + r];
        }
        net.n52_primitives_finger_finger_spread_open_out = net
            .n52_primitives_finger_finger_spread_open_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n52_primitives_finger_finger_spread_open_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C117_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[91 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].position (node)
    {
        net.n53_reflexes_contact_right_hand_thumb_flexion_position_in = [0.0; 1];
        for r in 0..1 {
            net.n53_reflexes_contact_right_hand_thumb_flexion_position_in[r]
                += net.lp3_x[116 + r];
        }
        net.n53_reflexes_contact_right_hand_thumb_flexion_position_out = net
            .n53_reflexes_contact_right_hand_thumb_flexion_position_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n53_reflexes_contact_right_hand_thumb_flexion_position_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C142_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[107 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].effort (node)
    {
        net.n54_reflexes_contact_right_hand_thumb_flexion_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n54_reflexes_contact_right_hand_thumb_flexion_effort_in[r]
                += net.lp3_x[117 + r];
        }
        net.n54_reflexes_contact_right_hand_thumb_flexion_effort_out = net
            .n54_reflexes_contact_right_hand_thumb_flexion_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n54_reflexes_contact_right_hand_thumb_flexion_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C144_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp5_u[r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].release (node)
    {
        net.n55_reflexes_contact_right_hand_thumb_flexion_release_in = [0.0; 1];
        for r in 0..1 {
            net.n55_reflexes_contact_right_hand_thumb_flexion_release_in[r]
                += net.lp3_x[118 + r];
        }
        net.n55_reflexes_contact_right_hand_thumb_flexion_release_out = net
            .n55_reflexes_contact_right_hand_thumb_flexion_release_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n55_reflexes_contact_right_hand_thumb_flexion_release_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C148_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[114 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].contact (node)
    {
        net.n56_reflexes_contact_right_hand_thumb_flexion_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n56_reflexes_contact_right_hand_thumb_flexion_contact_in[r]
                += net.lp3_x[115 + r];
        }
        net.n56_reflexes_contact_right_hand_thumb_flexion_contact_out = net
            .n56_reflexes_contact_right_hand_thumb_flexion_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n56_reflexes_contact_right_hand_thumb_flexion_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C153_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[119 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n56_reflexes_contact_right_hand_thumb_flexion_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C205_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[175 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].one (node)
    {
        net.n57_reflexes_contact_right_hand_thumb_flexion_one_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n57_reflexes_contact_right_hand_thumb_flexion_one_in[i],
        ));
        net.n57_reflexes_contact_right_hand_thumb_flexion_one_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n57_reflexes_contact_right_hand_thumb_flexion_one_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C145_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[111 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].position (node)
    {
        net.n58_reflexes_contact_right_hand_index_finger_distal_position_in = [0.0; 1];
        for r in 0..1 {
            net.n58_reflexes_contact_right_hand_index_finger_distal_position_in[r]
                += net.lp3_x[129 + r];
        }
        net.n58_reflexes_contact_right_hand_index_finger_distal_position_out = net
            .n58_reflexes_contact_right_hand_index_finger_distal_position_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n58_reflexes_contact_right_hand_index_finger_distal_position_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C154_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[120 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].effort (node)
    {
        net.n59_reflexes_contact_right_hand_index_finger_distal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n59_reflexes_contact_right_hand_index_finger_distal_effort_in[r]
                += net.lp3_x[130 + r];
        }
        net.n59_reflexes_contact_right_hand_index_finger_distal_effort_out = net
            .n59_reflexes_contact_right_hand_index_finger_distal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n59_reflexes_contact_right_hand_index_finger_distal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C156_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp5_u[1 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].release (node)
    {
        net.n60_reflexes_contact_right_hand_index_finger_distal_release_in = [0.0; 1];
        for r in 0..1 {
            net.n60_reflexes_contact_right_hand_index_finger_distal_release_in[r]
                += net.lp3_x[131 + r];
        }
        net.n60_reflexes_contact_right_hand_index_finger_distal_release_out = net
            .n60_reflexes_contact_right_hand_index_finger_distal_release_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n60_reflexes_contact_right_hand_index_finger_distal_release_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C160_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[127 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].contact (node)
    {
        net.n61_reflexes_contact_right_hand_index_finger_distal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n61_reflexes_contact_right_hand_index_finger_distal_contact_in[r]
                += net.lp3_x[128 + r];
        }
        net.n61_reflexes_contact_right_hand_index_finger_distal_contact_out = net
            .n61_reflexes_contact_right_hand_index_finger_distal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n61_reflexes_contact_right_hand_index_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C165_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[132 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n61_reflexes_contact_right_hand_index_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C233_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[198 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n61_reflexes_contact_right_hand_index_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C262_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[222 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].one (node)
    {
        net.n62_reflexes_contact_right_hand_index_finger_distal_one_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n62_reflexes_contact_right_hand_index_finger_distal_one_in[i],
        ));
        net.n62_reflexes_contact_right_hand_index_finger_distal_one_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n62_reflexes_contact_right_hand_index_finger_distal_one_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C157_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[124 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].position (node)
    {
        net.n63_reflexes_contact_right_hand_index_finger_proximal_position_in = [0.0; 1];
        for r in 0..1 {
            net.n63_reflexes_contact_right_hand_index_finger_proximal_position_in[r]
                += net.lp3_x[142 + r];
        }
        net.n63_reflexes_contact_right_hand_index_finger_proximal_position_out = net
            .n63_reflexes_contact_right_hand_index_finger_proximal_position_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n63_reflexes_contact_right_hand_index_finger_proximal_position_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C166_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[133 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].effort (node)
    {
        net.n64_reflexes_contact_right_hand_index_finger_proximal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n64_reflexes_contact_right_hand_index_finger_proximal_effort_in[r]
                += net.lp3_x[143 + r];
        }
        net.n64_reflexes_contact_right_hand_index_finger_proximal_effort_out = net
            .n64_reflexes_contact_right_hand_index_finger_proximal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n64_reflexes_contact_right_hand_index_finger_proximal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C168_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp5_u[2 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].release (node)
    {
        net.n65_reflexes_contact_right_hand_index_finger_proximal_release_in = [0.0; 1];
        for r in 0..1 {
            net.n65_reflexes_contact_right_hand_index_finger_proximal_release_in[r]
                += net.lp3_x[144 + r];
        }
        net.n65_reflexes_contact_right_hand_index_finger_proximal_release_out = net
            .n65_reflexes_contact_right_hand_index_finger_proximal_release_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n65_reflexes_contact_right_hand_index_finger_proximal_release_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C172_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[140 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].contact (node)
    {
        net.n66_reflexes_contact_right_hand_index_finger_proximal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n66_reflexes_contact_right_hand_index_finger_proximal_contact_in[r]
                += net.lp3_x[141 + r];
        }
        net.n66_reflexes_contact_right_hand_index_finger_proximal_contact_out = net
            .n66_reflexes_contact_right_hand_index_finger_proximal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n66_reflexes_contact_right_hand_index_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C177_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[145 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n66_reflexes_contact_right_hand_index_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C234_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[199 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n66_reflexes_contact_right_hand_index_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C263_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[223 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].one (node)
    {
        net.n67_reflexes_contact_right_hand_index_finger_proximal_one_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n67_reflexes_contact_right_hand_index_finger_proximal_one_in[i],
        ));
        net.n67_reflexes_contact_right_hand_index_finger_proximal_one_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n67_reflexes_contact_right_hand_index_finger_proximal_one_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C169_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[137 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].position (node)
    {
        net.n68_reflexes_contact_right_hand_middle_finger_proximal_position_in = [0.0; 1];
        for r in 0..1 {
            net.n68_reflexes_contact_right_hand_middle_finger_proximal_position_in[r]
                += net.lp3_x[155 + r];
        }
        net.n68_reflexes_contact_right_hand_middle_finger_proximal_position_out = net
            .n68_reflexes_contact_right_hand_middle_finger_proximal_position_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n68_reflexes_contact_right_hand_middle_finger_proximal_position_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C178_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[146 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].effort (node)
    {
        net.n69_reflexes_contact_right_hand_middle_finger_proximal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n69_reflexes_contact_right_hand_middle_finger_proximal_effort_in[r]
                += net.lp3_x[156 + r];
        }
        net.n69_reflexes_contact_right_hand_middle_finger_proximal_effort_out = net
            .n69_reflexes_contact_right_hand_middle_finger_proximal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n69_reflexes_contact_right_hand_middle_finger_proximal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C180_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp5_u[3 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].release (node)
    {
        net.n70_reflexes_contact_right_hand_middle_finger_proximal_release_in = [0.0; 1];
        for r in 0..1 {
            net.n70_reflexes_contact_right_hand_middle_finger_proximal_release_in[r]
                += net.lp3_x[157 + r];
        }
        net.n70_reflexes_contact_right_hand_middle_finger_proximal_release_out = net
            .n70_reflexes_contact_right_hand_middle_finger_proximal_release_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n70_reflexes_contact_right_hand_middle_finger_proximal_release_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C184_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[153 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].contact (node)
    {
        net.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_in[r]
                += net.lp3_x[154 + r];
        }
        net.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out = net
            .n71_reflexes_contact_right_hand_middle_finger_proximal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C189_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[158 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C291_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[246 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C320_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[270 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].one (node)
    {
        net.n72_reflexes_contact_right_hand_middle_finger_proximal_one_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n72_reflexes_contact_right_hand_middle_finger_proximal_one_in[i],
        ));
        net.n72_reflexes_contact_right_hand_middle_finger_proximal_one_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n72_reflexes_contact_right_hand_middle_finger_proximal_one_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C181_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[150 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].position (node)
    {
        net.n73_reflexes_contact_right_hand_middle_finger_distal_position_in = [0.0; 1];
        for r in 0..1 {
            net.n73_reflexes_contact_right_hand_middle_finger_distal_position_in[r]
                += net.lp3_x[168 + r];
        }
        net.n73_reflexes_contact_right_hand_middle_finger_distal_position_out = net
            .n73_reflexes_contact_right_hand_middle_finger_distal_position_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n73_reflexes_contact_right_hand_middle_finger_distal_position_out[r]
            });
            let mut acc = [0.0; 2];
            snnc_runtime::decode::dense(C190_COLS, &pre, &mut acc);
            for r in 0..2 {
                net.lp3_u[159 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].effort (node)
    {
        net.n74_reflexes_contact_right_hand_middle_finger_distal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n74_reflexes_contact_right_hand_middle_finger_distal_effort_in[r]
                += net.lp3_x[169 + r];
        }
        net.n74_reflexes_contact_right_hand_middle_finger_distal_effort_out = net
            .n74_reflexes_contact_right_hand_middle_finger_distal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n74_reflexes_contact_right_hand_middle_finger_distal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C192_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp5_u[4 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].release (node)
    {
        net.n75_reflexes_contact_right_hand_middle_finger_distal_release_in = [0.0; 1];
        for r in 0..1 {
            net.n75_reflexes_contact_right_hand_middle_finger_distal_release_in[r]
                += net.lp3_x[170 + r];
        }
        net.n75_reflexes_contact_right_hand_middle_finger_distal_release_out = net
            .n75_reflexes_contact_right_hand_middle_finger_distal_release_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n75_reflexes_contact_right_hand_middle_finger_distal_release_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C196_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[166 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].contact (node)
    {
        net.n76_reflexes_contact_right_hand_middle_finger_distal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n76_reflexes_contact_right_hand_middle_finger_distal_contact_in[r]
                += net.lp3_x[167 + r];
        }
        net.n76_reflexes_contact_right_hand_middle_finger_distal_contact_out = net
            .n76_reflexes_contact_right_hand_middle_finger_distal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n76_reflexes_contact_right_hand_middle_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C201_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[171 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n76_reflexes_contact_right_hand_middle_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C292_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[247 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n76_reflexes_contact_right_hand_middle_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C321_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[271 + r] = acc[r];
            }
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].one (node)
    {
        net.n77_reflexes_contact_right_hand_middle_finger_distal_one_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n77_reflexes_contact_right_hand_middle_finger_distal_one_in[i],
        ));
        net.n77_reflexes_contact_right_hand_middle_finger_distal_one_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n77_reflexes_contact_right_hand_middle_finger_distal_one_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C193_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[163 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Thumb_Flexion].contact (node)
    {
        net.n78_reflexes_gate_right_hand_thumb_flexion_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n78_reflexes_gate_right_hand_thumb_flexion_contact_in[r]
                += net.lp3_x[175 + r];
        }
        net.n78_reflexes_gate_right_hand_thumb_flexion_contact_out = net
            .n78_reflexes_gate_right_hand_thumb_flexion_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n78_reflexes_gate_right_hand_thumb_flexion_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C203_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[173 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Thumb_Flexion].gate (node)
    {
        net.n79_reflexes_gate_right_hand_thumb_flexion_gate_in = [0.0; 1];
        for r in 0..1 {
            net.n79_reflexes_gate_right_hand_thumb_flexion_gate_in[r]
                += net.lp3_x[174 + r];
        }
        net.n79_reflexes_gate_right_hand_thumb_flexion_gate_out = net
            .n79_reflexes_gate_right_hand_thumb_flexion_gate_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n79_reflexes_gate_right_hand_thumb_flexion_gate_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C228_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[194 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Thumb_Flexion].tonic (node)
    {
        net.n80_reflexes_gate_right_hand_thumb_flexion_tonic_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n80_reflexes_gate_right_hand_thumb_flexion_tonic_in[i],
        ));
        net.n80_reflexes_gate_right_hand_thumb_flexion_tonic_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n80_reflexes_gate_right_hand_thumb_flexion_tonic_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C202_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[172 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].target (node)
    {
        net.n81_reflexes_control_right_hand_thumb_flexion_target_in = [0.0; 1];
        for r in 0..1 {
            net.n81_reflexes_control_right_hand_thumb_flexion_target_in[r]
                += net.lp3_x[192 + r];
        }
        net.n81_reflexes_control_right_hand_thumb_flexion_target_out = net
            .n81_reflexes_control_right_hand_thumb_flexion_target_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n81_reflexes_control_right_hand_thumb_flexion_target_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C206_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[176 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].effort (node)
    {
        net.n82_reflexes_control_right_hand_thumb_flexion_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n82_reflexes_control_right_hand_thumb_flexion_effort_in[r]
                += net.lp3_x[193 + r];
        }
        net.n82_reflexes_control_right_hand_thumb_flexion_effort_out = net
            .n82_reflexes_control_right_hand_thumb_flexion_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n82_reflexes_control_right_hand_thumb_flexion_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C207_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[177 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].inhibit (node)
    {
        net.n83_reflexes_control_right_hand_thumb_flexion_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n83_reflexes_control_right_hand_thumb_flexion_inhibit_in[r]
                += net.lp3_x[194 + r];
        }
        net.n83_reflexes_control_right_hand_thumb_flexion_inhibit_out = net
            .n83_reflexes_control_right_hand_thumb_flexion_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n83_reflexes_control_right_hand_thumb_flexion_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C222_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[188 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n83_reflexes_control_right_hand_thumb_flexion_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C223_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[189 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n83_reflexes_control_right_hand_thumb_flexion_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C224_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[190 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n83_reflexes_control_right_hand_thumb_flexion_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C225_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[191 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].y (node)
    {
        net.n84_reflexes_control_right_hand_thumb_flexion_y_in = [0.0; 1];
        for r in 0..1 {
            net.n84_reflexes_control_right_hand_thumb_flexion_y_in[r]
                += net.lp3_x[187 + r];
        }
        net.n84_reflexes_control_right_hand_thumb_flexion_y_out = net
            .n84_reflexes_control_right_hand_thumb_flexion_y_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n84_reflexes_control_right_hand_thumb_flexion_y_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C229_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp4_u[9 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_fast.u (node)
    {
        net.n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_in = [0.0; 1];
        for r in 0..1 {
            net.n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_in[r]
                += net.lp3_x[180 + r];
        }
        net.n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_out = net
            .n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n85_reflexes_control_right_hand_thumb_flexion_i_fast_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C208_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[4 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_fast.reset (node)
    {
        net.n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_in[r]
                += net.lp3_x[189 + r];
        }
        net.n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_out = net
            .n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n86_reflexes_control_right_hand_thumb_flexion_i_fast_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C210_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[178 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_fast.value (node)
    {
        net.n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_in = [0.0; 1];
        for r in 0..1 {
            net.n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_in[r]
                += net.lp3_x[179 + r];
        }
        net.n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_out = net
            .n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n87_reflexes_control_right_hand_thumb_flexion_i_fast_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C219_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[185 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_slow.u (node)
    {
        net.n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_in = [0.0; 1];
        for r in 0..1 {
            net.n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_in[r]
                += net.lp3_x[183 + r];
        }
        net.n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_out = net
            .n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n88_reflexes_control_right_hand_thumb_flexion_i_slow_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C213_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp6_u[r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_slow.reset (node)
    {
        net.n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_in[r]
                += net.lp3_x[190 + r];
        }
        net.n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_out = net
            .n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n89_reflexes_control_right_hand_thumb_flexion_i_slow_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C215_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[181 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_slow.value (node)
    {
        net.n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_in = [0.0; 1];
        for r in 0..1 {
            net.n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_in[r]
                += net.lp3_x[182 + r];
        }
        net.n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_out = net
            .n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n90_reflexes_control_right_hand_thumb_flexion_i_slow_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C220_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[186 + r] = acc[r];
            }
        }
    }
    // reflexes.target[Right_Hand_Thumb_Flexion] (node)
    {
        net.n91_reflexes_target_right_hand_thumb_flexion_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n91_reflexes_target_right_hand_thumb_flexion_in[i],
        ));
        net.n91_reflexes_target_right_hand_thumb_flexion_out[0] = <F as snnc_runtime::Real>::from_f64(
            net.params.effort_target_right_hand_thumb_flexion,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n91_reflexes_target_right_hand_thumb_flexion_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C226_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[192 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Distal].contact (node)
    {
        net.n92_reflexes_gate_right_hand_index_finger_distal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n92_reflexes_gate_right_hand_index_finger_distal_contact_in[r]
                += net.lp3_x[198 + r];
        }
        for r in 0..1 {
            net.n92_reflexes_gate_right_hand_index_finger_distal_contact_in[r]
                += net.lp3_x[199 + r];
        }
        net.n92_reflexes_gate_right_hand_index_finger_distal_contact_out = net
            .n92_reflexes_gate_right_hand_index_finger_distal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n92_reflexes_gate_right_hand_index_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C231_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[196 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Distal].gate (node)
    {
        net.n93_reflexes_gate_right_hand_index_finger_distal_gate_in = [0.0; 1];
        for r in 0..1 {
            net.n93_reflexes_gate_right_hand_index_finger_distal_gate_in[r]
                += net.lp3_x[197 + r];
        }
        net.n93_reflexes_gate_right_hand_index_finger_distal_gate_out = net
            .n93_reflexes_gate_right_hand_index_finger_distal_gate_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n93_reflexes_gate_right_hand_index_finger_distal_gate_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C257_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[218 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Distal].tonic (node)
    {
        net.n94_reflexes_gate_right_hand_index_finger_distal_tonic_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n94_reflexes_gate_right_hand_index_finger_distal_tonic_in[i],
        ));
        net.n94_reflexes_gate_right_hand_index_finger_distal_tonic_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n94_reflexes_gate_right_hand_index_finger_distal_tonic_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C230_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[195 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].target (node)
    {
        net.n95_reflexes_control_right_hand_index_finger_distal_target_in = [0.0; 1];
        for r in 0..1 {
            net.n95_reflexes_control_right_hand_index_finger_distal_target_in[r]
                += net.lp3_x[216 + r];
        }
        net.n95_reflexes_control_right_hand_index_finger_distal_target_out = net
            .n95_reflexes_control_right_hand_index_finger_distal_target_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n95_reflexes_control_right_hand_index_finger_distal_target_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C235_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[200 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].effort (node)
    {
        net.n96_reflexes_control_right_hand_index_finger_distal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n96_reflexes_control_right_hand_index_finger_distal_effort_in[r]
                += net.lp3_x[217 + r];
        }
        net.n96_reflexes_control_right_hand_index_finger_distal_effort_out = net
            .n96_reflexes_control_right_hand_index_finger_distal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n96_reflexes_control_right_hand_index_finger_distal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C236_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[201 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].inhibit (node)
    {
        net.n97_reflexes_control_right_hand_index_finger_distal_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n97_reflexes_control_right_hand_index_finger_distal_inhibit_in[r]
                += net.lp3_x[218 + r];
        }
        net.n97_reflexes_control_right_hand_index_finger_distal_inhibit_out = net
            .n97_reflexes_control_right_hand_index_finger_distal_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n97_reflexes_control_right_hand_index_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C251_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[212 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n97_reflexes_control_right_hand_index_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C252_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[213 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n97_reflexes_control_right_hand_index_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C253_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[214 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n97_reflexes_control_right_hand_index_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C254_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[215 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].y (node)
    {
        net.n98_reflexes_control_right_hand_index_finger_distal_y_in = [0.0; 1];
        for r in 0..1 {
            net.n98_reflexes_control_right_hand_index_finger_distal_y_in[r]
                += net.lp3_x[211 + r];
        }
        net.n98_reflexes_control_right_hand_index_finger_distal_y_out = net
            .n98_reflexes_control_right_hand_index_finger_distal_y_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n98_reflexes_control_right_hand_index_finger_distal_y_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C258_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp4_u[10 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.u (node)
    {
        net.n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_in = [0.0; 1];
        for r in 0..1 {
            net.n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_in[r]
                += net.lp3_x[204 + r];
        }
        net.n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_out = net
            .n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n99_reflexes_control_right_hand_index_finger_distal_i_fast_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C237_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[6 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.reset (node)
    {
        net.n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_in[r]
                += net.lp3_x[213 + r];
        }
        net.n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_out = net
            .n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n100_reflexes_control_right_hand_index_finger_distal_i_fast_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C239_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[202 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.value (node)
    {
        net.n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_in = [0.0; 1];
        for r in 0..1 {
            net.n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_in[r]
                += net.lp3_x[203 + r];
        }
        net.n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_out = net
            .n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n101_reflexes_control_right_hand_index_finger_distal_i_fast_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C248_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[209 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.u (node)
    {
        net.n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_in = [0.0; 1];
        for r in 0..1 {
            net.n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_in[r]
                += net.lp3_x[207 + r];
        }
        net.n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_out = net
            .n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n102_reflexes_control_right_hand_index_finger_distal_i_slow_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C242_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp6_u[2 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.reset (node)
    {
        net.n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_in[r]
                += net.lp3_x[214 + r];
        }
        net.n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_out = net
            .n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n103_reflexes_control_right_hand_index_finger_distal_i_slow_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C244_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[205 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.value (node)
    {
        net.n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_in = [0.0; 1];
        for r in 0..1 {
            net.n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_in[r]
                += net.lp3_x[206 + r];
        }
        net.n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_out = net
            .n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n104_reflexes_control_right_hand_index_finger_distal_i_slow_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C249_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[210 + r] = acc[r];
            }
        }
    }
    // reflexes.target[Right_Hand_Index_Finger_Distal] (node)
    {
        net.n105_reflexes_target_right_hand_index_finger_distal_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n105_reflexes_target_right_hand_index_finger_distal_in[i],
        ));
        net.n105_reflexes_target_right_hand_index_finger_distal_out[0] = <F as snnc_runtime::Real>::from_f64(
            net.params.effort_target_right_hand_index_finger_distal,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n105_reflexes_target_right_hand_index_finger_distal_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C255_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[216 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Proximal].contact (node)
    {
        net.n106_reflexes_gate_right_hand_index_finger_proximal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n106_reflexes_gate_right_hand_index_finger_proximal_contact_in[r]
                += net.lp3_x[222 + r];
        }
        for r in 0..1 {
            net.n106_reflexes_gate_right_hand_index_finger_proximal_contact_in[r]
                += net.lp3_x[223 + r];
        }
        net.n106_reflexes_gate_right_hand_index_finger_proximal_contact_out = net
            .n106_reflexes_gate_right_hand_index_finger_proximal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n106_reflexes_gate_right_hand_index_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C260_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[220 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Proximal].gate (node)
    {
        net.n107_reflexes_gate_right_hand_index_finger_proximal_gate_in = [0.0; 1];
        for r in 0..1 {
            net.n107_reflexes_gate_right_hand_index_finger_proximal_gate_in[r]
                += net.lp3_x[221 + r];
        }
        net.n107_reflexes_gate_right_hand_index_finger_proximal_gate_out = net
            .n107_reflexes_gate_right_hand_index_finger_proximal_gate_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n107_reflexes_gate_right_hand_index_finger_proximal_gate_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C286_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[242 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Proximal].tonic (node)
    {
        net.n108_reflexes_gate_right_hand_index_finger_proximal_tonic_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n108_reflexes_gate_right_hand_index_finger_proximal_tonic_in[i],
        ));
        net.n108_reflexes_gate_right_hand_index_finger_proximal_tonic_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n108_reflexes_gate_right_hand_index_finger_proximal_tonic_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C259_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[219 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].target (node)
    {
        net.n109_reflexes_control_right_hand_index_finger_proximal_target_in = [0.0; 1];
        for r in 0..1 {
            net.n109_reflexes_control_right_hand_index_finger_proximal_target_in[r]
                += net.lp3_x[240 + r];
        }
        net.n109_reflexes_control_right_hand_index_finger_proximal_target_out = net
            .n109_reflexes_control_right_hand_index_finger_proximal_target_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n109_reflexes_control_right_hand_index_finger_proximal_target_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C264_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[224 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].effort (node)
    {
        net.n110_reflexes_control_right_hand_index_finger_proximal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n110_reflexes_control_right_hand_index_finger_proximal_effort_in[r]
                += net.lp3_x[241 + r];
        }
        net.n110_reflexes_control_right_hand_index_finger_proximal_effort_out = net
            .n110_reflexes_control_right_hand_index_finger_proximal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n110_reflexes_control_right_hand_index_finger_proximal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C265_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[225 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].inhibit (node)
    {
        net.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_in[r]
                += net.lp3_x[242 + r];
        }
        net.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out = net
            .n111_reflexes_control_right_hand_index_finger_proximal_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C280_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[236 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C281_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[237 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C282_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[238 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n111_reflexes_control_right_hand_index_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C283_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[239 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].y (node)
    {
        net.n112_reflexes_control_right_hand_index_finger_proximal_y_in = [0.0; 1];
        for r in 0..1 {
            net.n112_reflexes_control_right_hand_index_finger_proximal_y_in[r]
                += net.lp3_x[235 + r];
        }
        net.n112_reflexes_control_right_hand_index_finger_proximal_y_out = net
            .n112_reflexes_control_right_hand_index_finger_proximal_y_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n112_reflexes_control_right_hand_index_finger_proximal_y_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C287_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp4_u[11 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.u (node)
    {
        net.n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_in = [0.0; 1];
        for r in 0..1 {
            net.n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_in[r]
                += net.lp3_x[228 + r];
        }
        net.n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_out = net
            .n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n113_reflexes_control_right_hand_index_finger_proximal_i_fast_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C266_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[8 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.reset (node)
    {
        net.n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_in[r]
                += net.lp3_x[237 + r];
        }
        net.n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_out = net
            .n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n114_reflexes_control_right_hand_index_finger_proximal_i_fast_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C268_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[226 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.value (node)
    {
        net.n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_in = [0.0; 1];
        for r in 0..1 {
            net.n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_in[r]
                += net.lp3_x[227 + r];
        }
        net.n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_out = net
            .n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n115_reflexes_control_right_hand_index_finger_proximal_i_fast_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C277_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[233 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.u (node)
    {
        net.n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_in = [0.0; 1];
        for r in 0..1 {
            net.n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_in[r]
                += net.lp3_x[231 + r];
        }
        net.n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_out = net
            .n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n116_reflexes_control_right_hand_index_finger_proximal_i_slow_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C271_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp6_u[4 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.reset (node)
    {
        net.n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_in[r]
                += net.lp3_x[238 + r];
        }
        net.n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_out = net
            .n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n117_reflexes_control_right_hand_index_finger_proximal_i_slow_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C273_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[229 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.value (node)
    {
        net.n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_in = [0.0; 1];
        for r in 0..1 {
            net.n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_in[r]
                += net.lp3_x[230 + r];
        }
        net.n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_out = net
            .n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n118_reflexes_control_right_hand_index_finger_proximal_i_slow_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C278_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[234 + r] = acc[r];
            }
        }
    }
    // reflexes.target[Right_Hand_Index_Finger_Proximal] (node)
    {
        net.n119_reflexes_target_right_hand_index_finger_proximal_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n119_reflexes_target_right_hand_index_finger_proximal_in[i],
        ));
        net.n119_reflexes_target_right_hand_index_finger_proximal_out[0] = <F as snnc_runtime::Real>::from_f64(
            net.params.effort_target_right_hand_index_finger_proximal,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n119_reflexes_target_right_hand_index_finger_proximal_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C284_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[240 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Proximal].contact (node)
    {
        net.n120_reflexes_gate_right_hand_middle_finger_proximal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n120_reflexes_gate_right_hand_middle_finger_proximal_contact_in[r]
                += net.lp3_x[246 + r];
        }
        for r in 0..1 {
            net.n120_reflexes_gate_right_hand_middle_finger_proximal_contact_in[r]
                += net.lp3_x[247 + r];
        }
        net.n120_reflexes_gate_right_hand_middle_finger_proximal_contact_out = net
            .n120_reflexes_gate_right_hand_middle_finger_proximal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n120_reflexes_gate_right_hand_middle_finger_proximal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C289_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[244 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Proximal].gate (node)
    {
        net.n121_reflexes_gate_right_hand_middle_finger_proximal_gate_in = [0.0; 1];
        for r in 0..1 {
            net.n121_reflexes_gate_right_hand_middle_finger_proximal_gate_in[r]
                += net.lp3_x[245 + r];
        }
        net.n121_reflexes_gate_right_hand_middle_finger_proximal_gate_out = net
            .n121_reflexes_gate_right_hand_middle_finger_proximal_gate_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n121_reflexes_gate_right_hand_middle_finger_proximal_gate_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C315_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[266 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Proximal].tonic (node)
    {
        net.n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_in[i],
        ));
        net.n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n122_reflexes_gate_right_hand_middle_finger_proximal_tonic_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C288_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[243 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].target (node)
    {
        net.n123_reflexes_control_right_hand_middle_finger_proximal_target_in = [0.0; 1];
        for r in 0..1 {
            net.n123_reflexes_control_right_hand_middle_finger_proximal_target_in[r]
                += net.lp3_x[264 + r];
        }
        net.n123_reflexes_control_right_hand_middle_finger_proximal_target_out = net
            .n123_reflexes_control_right_hand_middle_finger_proximal_target_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n123_reflexes_control_right_hand_middle_finger_proximal_target_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C293_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[248 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].effort (node)
    {
        net.n124_reflexes_control_right_hand_middle_finger_proximal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n124_reflexes_control_right_hand_middle_finger_proximal_effort_in[r]
                += net.lp3_x[265 + r];
        }
        net.n124_reflexes_control_right_hand_middle_finger_proximal_effort_out = net
            .n124_reflexes_control_right_hand_middle_finger_proximal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n124_reflexes_control_right_hand_middle_finger_proximal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C294_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[249 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].inhibit (node)
    {
        net.n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_in[r]
                += net.lp3_x[266 + r];
        }
        net.n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out = net
            .n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C309_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[260 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C310_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[261 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C311_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[262 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n125_reflexes_control_right_hand_middle_finger_proximal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C312_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[263 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].y (node)
    {
        net.n126_reflexes_control_right_hand_middle_finger_proximal_y_in = [0.0; 1];
        for r in 0..1 {
            net.n126_reflexes_control_right_hand_middle_finger_proximal_y_in[r]
                += net.lp3_x[259 + r];
        }
        net.n126_reflexes_control_right_hand_middle_finger_proximal_y_out = net
            .n126_reflexes_control_right_hand_middle_finger_proximal_y_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n126_reflexes_control_right_hand_middle_finger_proximal_y_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C316_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp4_u[12 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.u (node)
    {
        net.n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_in = [0.0; 1];
        for r in 0..1 {
            net.n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_in[r]
                += net.lp3_x[252 + r];
        }
        net.n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_out = net
            .n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n127_reflexes_control_right_hand_middle_finger_proximal_i_fast_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C295_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[10 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.reset (node)
    {
        net.n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_in = [0.0; 1];
        for r in 0..1 {
            net
                .n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_in[r]
                += net.lp3_x[261 + r];
        }
        net.n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_out = net
            .n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n128_reflexes_control_right_hand_middle_finger_proximal_i_fast_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C297_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[250 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.value (node)
    {
        net.n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_in = [0.0; 1];
        for r in 0..1 {
            net
                .n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_in[r]
                += net.lp3_x[251 + r];
        }
        net.n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_out = net
            .n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n129_reflexes_control_right_hand_middle_finger_proximal_i_fast_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C306_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[257 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.u (node)
    {
        net.n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_in = [0.0; 1];
        for r in 0..1 {
            net.n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_in[r]
                += net.lp3_x[255 + r];
        }
        net.n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_out = net
            .n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n130_reflexes_control_right_hand_middle_finger_proximal_i_slow_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C300_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp6_u[6 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.reset (node)
    {
        net.n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_in = [0.0; 1];
        for r in 0..1 {
            net
                .n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_in[r]
                += net.lp3_x[262 + r];
        }
        net.n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_out = net
            .n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n131_reflexes_control_right_hand_middle_finger_proximal_i_slow_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C302_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[253 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.value (node)
    {
        net.n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_in = [0.0; 1];
        for r in 0..1 {
            net
                .n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_in[r]
                += net.lp3_x[254 + r];
        }
        net.n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_out = net
            .n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n132_reflexes_control_right_hand_middle_finger_proximal_i_slow_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C307_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[258 + r] = acc[r];
            }
        }
    }
    // reflexes.target[Right_Hand_Middle_Finger_Proximal] (node)
    {
        net.n133_reflexes_target_right_hand_middle_finger_proximal_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n133_reflexes_target_right_hand_middle_finger_proximal_in[i],
        ));
        net.n133_reflexes_target_right_hand_middle_finger_proximal_out[0] = <F as snnc_runtime::Real>::from_f64(
            net.params.effort_target_right_hand_middle_finger_proximal,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n133_reflexes_target_right_hand_middle_finger_proximal_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C313_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[264 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Distal].contact (node)
    {
        net.n134_reflexes_gate_right_hand_middle_finger_distal_contact_in = [0.0; 1];
        for r in 0..1 {
            net.n134_reflexes_gate_right_hand_middle_finger_distal_contact_in[r]
                += net.lp3_x[270 + r];
        }
        for r in 0..1 {
            net.n134_reflexes_gate_right_hand_middle_finger_distal_contact_in[r]
                += net.lp3_x[271 + r];
        }
        net.n134_reflexes_gate_right_hand_middle_finger_distal_contact_out = net
            .n134_reflexes_gate_right_hand_middle_finger_distal_contact_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n134_reflexes_gate_right_hand_middle_finger_distal_contact_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C318_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[268 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Distal].gate (node)
    {
        net.n135_reflexes_gate_right_hand_middle_finger_distal_gate_in = [0.0; 1];
        for r in 0..1 {
            net.n135_reflexes_gate_right_hand_middle_finger_distal_gate_in[r]
                += net.lp3_x[269 + r];
        }
        net.n135_reflexes_gate_right_hand_middle_finger_distal_gate_out = net
            .n135_reflexes_gate_right_hand_middle_finger_distal_gate_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n135_reflexes_gate_right_hand_middle_finger_distal_gate_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C344_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[290 + r] = acc[r];
            }
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Distal].tonic (node)
    {
        net.n136_reflexes_gate_right_hand_middle_finger_distal_tonic_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n136_reflexes_gate_right_hand_middle_finger_distal_tonic_in[i],
        ));
        net.n136_reflexes_gate_right_hand_middle_finger_distal_tonic_out[0] = <F as snnc_runtime::Real>::from_f64(
            1.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n136_reflexes_gate_right_hand_middle_finger_distal_tonic_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C317_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[267 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].target (node)
    {
        net.n137_reflexes_control_right_hand_middle_finger_distal_target_in = [0.0; 1];
        for r in 0..1 {
            net.n137_reflexes_control_right_hand_middle_finger_distal_target_in[r]
                += net.lp3_x[288 + r];
        }
        net.n137_reflexes_control_right_hand_middle_finger_distal_target_out = net
            .n137_reflexes_control_right_hand_middle_finger_distal_target_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n137_reflexes_control_right_hand_middle_finger_distal_target_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C322_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[272 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].effort (node)
    {
        net.n138_reflexes_control_right_hand_middle_finger_distal_effort_in = [0.0; 1];
        for r in 0..1 {
            net.n138_reflexes_control_right_hand_middle_finger_distal_effort_in[r]
                += net.lp3_x[289 + r];
        }
        net.n138_reflexes_control_right_hand_middle_finger_distal_effort_out = net
            .n138_reflexes_control_right_hand_middle_finger_distal_effort_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n138_reflexes_control_right_hand_middle_finger_distal_effort_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C323_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[273 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].inhibit (node)
    {
        net.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_in = [0.0; 1];
        for r in 0..1 {
            net.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_in[r]
                += net.lp3_x[290 + r];
        }
        net.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out = net
            .n139_reflexes_control_right_hand_middle_finger_distal_inhibit_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C338_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[284 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C339_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[285 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C340_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[286 + r] = acc[r];
            }
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n139_reflexes_control_right_hand_middle_finger_distal_inhibit_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C341_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[287 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].y (node)
    {
        net.n140_reflexes_control_right_hand_middle_finger_distal_y_in = [0.0; 1];
        for r in 0..1 {
            net.n140_reflexes_control_right_hand_middle_finger_distal_y_in[r]
                += net.lp3_x[283 + r];
        }
        net.n140_reflexes_control_right_hand_middle_finger_distal_y_out = net
            .n140_reflexes_control_right_hand_middle_finger_distal_y_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n140_reflexes_control_right_hand_middle_finger_distal_y_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C345_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp4_u[13 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.u (node)
    {
        net.n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_in = [0.0; 1];
        for r in 0..1 {
            net.n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_in[r]
                += net.lp3_x[276 + r];
        }
        net.n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_out = net
            .n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n141_reflexes_control_right_hand_middle_finger_distal_i_fast_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C324_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp2_u[12 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.reset (node)
    {
        net.n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_in[r]
                += net.lp3_x[285 + r];
        }
        net.n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_out = net
            .n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n142_reflexes_control_right_hand_middle_finger_distal_i_fast_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C326_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[274 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.value (node)
    {
        net.n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_in = [0.0; 1];
        for r in 0..1 {
            net.n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_in[r]
                += net.lp3_x[275 + r];
        }
        net.n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_out = net
            .n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n143_reflexes_control_right_hand_middle_finger_distal_i_fast_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C335_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[281 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.u (node)
    {
        net.n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_in = [0.0; 1];
        for r in 0..1 {
            net.n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_in[r]
                += net.lp3_x[279 + r];
        }
        net.n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_out = net
            .n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n144_reflexes_control_right_hand_middle_finger_distal_i_slow_u_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C329_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp6_u[8 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.reset (node)
    {
        net.n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_in = [0.0; 1];
        for r in 0..1 {
            net.n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_in[r]
                += net.lp3_x[286 + r];
        }
        net.n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_out = net
            .n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n145_reflexes_control_right_hand_middle_finger_distal_i_slow_reset_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C331_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[277 + r] = acc[r];
            }
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.value (node)
    {
        net.n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_in = [0.0; 1];
        for r in 0..1 {
            net.n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_in[r]
                += net.lp3_x[278 + r];
        }
        net.n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_out = net
            .n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_in;
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net
                    .n146_reflexes_control_right_hand_middle_finger_distal_i_slow_value_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C336_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[282 + r] = acc[r];
            }
        }
    }
    // reflexes.target[Right_Hand_Middle_Finger_Distal] (node)
    {
        net.n147_reflexes_target_right_hand_middle_finger_distal_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n147_reflexes_target_right_hand_middle_finger_distal_in[i],
        ));
        net.n147_reflexes_target_right_hand_middle_finger_distal_out[0] = <F as snnc_runtime::Real>::from_f64(
            net.params.effort_target_right_hand_middle_finger_distal,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n147_reflexes_target_right_hand_middle_finger_distal_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C342_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp3_u[288 + r] = acc[r];
            }
        }
    }
    // primitives.hand[cylinder].osc.osc (ensemble, 200 neurons)
    {
        net.e0_primitives_hand_cylinder_osc_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e0_primitives_hand_cylinder_osc_osc_in[r] += net.lp0_x[r];
        }
        for r in 0..2 {
            net.e0_primitives_hand_cylinder_osc_osc_in[r] += net.lp0_x[2 + r];
        }
        for r in 0..2 {
            net.e0_primitives_hand_cylinder_osc_osc_in[r] += net.lp0_x[4 + r];
        }
        unsafe {
            lif_step_encoded(
                &E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_LIF,
                E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_ENC,
                E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_BIAS,
                &net.e0_primitives_hand_cylinder_osc_osc_in,
                &[],
                &[],
                &mut net.e0_primitives_hand_cylinder_osc_osc_v,
                &mut net.e0_primitives_hand_cylinder_osc_osc_r,
                &mut net.e0_primitives_hand_cylinder_osc_osc_p,
                &mut [],
                &mut net.e0_primitives_hand_cylinder_osc_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E0_PRIMITIVES_HAND_CYLINDER_OSC_OSC_COLS,
            &net.e0_primitives_hand_cylinder_osc_osc_spk,
            &mut net.e0_primitives_hand_cylinder_osc_osc_acc,
        );
        for r in 0..2 {
            net.lp0_u[r] = net.e0_primitives_hand_cylinder_osc_osc_acc[r];
        }
        for r in 0..2 {
            net.lp0_u[2 + r] = net.e0_primitives_hand_cylinder_osc_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[r] = net.e0_primitives_hand_cylinder_osc_osc_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[1 + r] = net.e0_primitives_hand_cylinder_osc_osc_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[2 + r] = net.e0_primitives_hand_cylinder_osc_osc_acc[6 + r];
        }
    }
    // primitives.hand[cylinder].state (ensemble, 200 neurons)
    {
        net.e1_primitives_hand_cylinder_state_in = [0.0; 2];
        for r in 0..2 {
            net.e1_primitives_hand_cylinder_state_in[r] += net.lp3_x[4 + r];
        }
        for r in 0..2 {
            net.e1_primitives_hand_cylinder_state_in[r] += net.lp3_x[6 + r];
        }
        unsafe {
            lif_step_encoded(
                &E1_PRIMITIVES_HAND_CYLINDER_STATE_LIF,
                E1_PRIMITIVES_HAND_CYLINDER_STATE_ENC,
                E1_PRIMITIVES_HAND_CYLINDER_STATE_BIAS,
                &net.e1_primitives_hand_cylinder_state_in,
                &[],
                &[],
                &mut net.e1_primitives_hand_cylinder_state_v,
                &mut net.e1_primitives_hand_cylinder_state_r,
                &mut net.e1_primitives_hand_cylinder_state_p,
                &mut [],
                &mut net.e1_primitives_hand_cylinder_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E1_PRIMITIVES_HAND_CYLINDER_STATE_COLS,
            &net.e1_primitives_hand_cylinder_state_spk,
            &mut net.e1_primitives_hand_cylinder_state_acc,
        );
        for r in 0..1 {
            net.lp3_u[44 + r] = net.e1_primitives_hand_cylinder_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[52 + r] = net.e1_primitives_hand_cylinder_state_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[60 + r] = net.e1_primitives_hand_cylinder_state_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[68 + r] = net.e1_primitives_hand_cylinder_state_acc[3 + r];
        }
        for r in 0..1 {
            net.lp3_u[76 + r] = net.e1_primitives_hand_cylinder_state_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[84 + r] = net.e1_primitives_hand_cylinder_state_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[92 + r] = net.e1_primitives_hand_cylinder_state_acc[6 + r];
        }
    }
    // primitives.hand[pinch].osc.osc (ensemble, 200 neurons)
    {
        net.e2_primitives_hand_pinch_osc_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e2_primitives_hand_pinch_osc_osc_in[r] += net.lp0_x[6 + r];
        }
        for r in 0..2 {
            net.e2_primitives_hand_pinch_osc_osc_in[r] += net.lp0_x[8 + r];
        }
        for r in 0..2 {
            net.e2_primitives_hand_pinch_osc_osc_in[r] += net.lp0_x[10 + r];
        }
        unsafe {
            lif_step_encoded(
                &E2_PRIMITIVES_HAND_PINCH_OSC_OSC_LIF,
                E2_PRIMITIVES_HAND_PINCH_OSC_OSC_ENC,
                E2_PRIMITIVES_HAND_PINCH_OSC_OSC_BIAS,
                &net.e2_primitives_hand_pinch_osc_osc_in,
                &[],
                &[],
                &mut net.e2_primitives_hand_pinch_osc_osc_v,
                &mut net.e2_primitives_hand_pinch_osc_osc_r,
                &mut net.e2_primitives_hand_pinch_osc_osc_p,
                &mut [],
                &mut net.e2_primitives_hand_pinch_osc_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E2_PRIMITIVES_HAND_PINCH_OSC_OSC_COLS,
            &net.e2_primitives_hand_pinch_osc_osc_spk,
            &mut net.e2_primitives_hand_pinch_osc_osc_acc,
        );
        for r in 0..2 {
            net.lp0_u[6 + r] = net.e2_primitives_hand_pinch_osc_osc_acc[r];
        }
        for r in 0..2 {
            net.lp0_u[8 + r] = net.e2_primitives_hand_pinch_osc_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[10 + r] = net.e2_primitives_hand_pinch_osc_osc_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[11 + r] = net.e2_primitives_hand_pinch_osc_osc_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[12 + r] = net.e2_primitives_hand_pinch_osc_osc_acc[6 + r];
        }
    }
    // primitives.hand[pinch].state (ensemble, 200 neurons)
    {
        net.e3_primitives_hand_pinch_state_in = [0.0; 2];
        for r in 0..2 {
            net.e3_primitives_hand_pinch_state_in[r] += net.lp3_x[14 + r];
        }
        for r in 0..2 {
            net.e3_primitives_hand_pinch_state_in[r] += net.lp3_x[16 + r];
        }
        unsafe {
            lif_step_encoded(
                &E3_PRIMITIVES_HAND_PINCH_STATE_LIF,
                E3_PRIMITIVES_HAND_PINCH_STATE_ENC,
                E3_PRIMITIVES_HAND_PINCH_STATE_BIAS,
                &net.e3_primitives_hand_pinch_state_in,
                &[],
                &[],
                &mut net.e3_primitives_hand_pinch_state_v,
                &mut net.e3_primitives_hand_pinch_state_r,
                &mut net.e3_primitives_hand_pinch_state_p,
                &mut [],
                &mut net.e3_primitives_hand_pinch_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E3_PRIMITIVES_HAND_PINCH_STATE_COLS,
            &net.e3_primitives_hand_pinch_state_spk,
            &mut net.e3_primitives_hand_pinch_state_acc,
        );
        for r in 0..1 {
            net.lp3_u[45 + r] = net.e3_primitives_hand_pinch_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[53 + r] = net.e3_primitives_hand_pinch_state_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[61 + r] = net.e3_primitives_hand_pinch_state_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[69 + r] = net.e3_primitives_hand_pinch_state_acc[3 + r];
        }
        for r in 0..1 {
            net.lp3_u[77 + r] = net.e3_primitives_hand_pinch_state_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[85 + r] = net.e3_primitives_hand_pinch_state_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[93 + r] = net.e3_primitives_hand_pinch_state_acc[6 + r];
        }
    }
    // primitives.hand[sphere].osc.osc (ensemble, 200 neurons)
    {
        net.e4_primitives_hand_sphere_osc_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e4_primitives_hand_sphere_osc_osc_in[r] += net.lp0_x[12 + r];
        }
        for r in 0..2 {
            net.e4_primitives_hand_sphere_osc_osc_in[r] += net.lp0_x[14 + r];
        }
        for r in 0..2 {
            net.e4_primitives_hand_sphere_osc_osc_in[r] += net.lp0_x[16 + r];
        }
        unsafe {
            lif_step_encoded(
                &E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_LIF,
                E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_ENC,
                E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_BIAS,
                &net.e4_primitives_hand_sphere_osc_osc_in,
                &[],
                &[],
                &mut net.e4_primitives_hand_sphere_osc_osc_v,
                &mut net.e4_primitives_hand_sphere_osc_osc_r,
                &mut net.e4_primitives_hand_sphere_osc_osc_p,
                &mut [],
                &mut net.e4_primitives_hand_sphere_osc_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E4_PRIMITIVES_HAND_SPHERE_OSC_OSC_COLS,
            &net.e4_primitives_hand_sphere_osc_osc_spk,
            &mut net.e4_primitives_hand_sphere_osc_osc_acc,
        );
        for r in 0..2 {
            net.lp0_u[12 + r] = net.e4_primitives_hand_sphere_osc_osc_acc[r];
        }
        for r in 0..2 {
            net.lp0_u[14 + r] = net.e4_primitives_hand_sphere_osc_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[20 + r] = net.e4_primitives_hand_sphere_osc_osc_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[21 + r] = net.e4_primitives_hand_sphere_osc_osc_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[22 + r] = net.e4_primitives_hand_sphere_osc_osc_acc[6 + r];
        }
    }
    // primitives.hand[sphere].state (ensemble, 200 neurons)
    {
        net.e5_primitives_hand_sphere_state_in = [0.0; 2];
        for r in 0..2 {
            net.e5_primitives_hand_sphere_state_in[r] += net.lp3_x[24 + r];
        }
        for r in 0..2 {
            net.e5_primitives_hand_sphere_state_in[r] += net.lp3_x[26 + r];
        }
        unsafe {
            lif_step_encoded(
                &E5_PRIMITIVES_HAND_SPHERE_STATE_LIF,
                E5_PRIMITIVES_HAND_SPHERE_STATE_ENC,
                E5_PRIMITIVES_HAND_SPHERE_STATE_BIAS,
                &net.e5_primitives_hand_sphere_state_in,
                &[],
                &[],
                &mut net.e5_primitives_hand_sphere_state_v,
                &mut net.e5_primitives_hand_sphere_state_r,
                &mut net.e5_primitives_hand_sphere_state_p,
                &mut [],
                &mut net.e5_primitives_hand_sphere_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E5_PRIMITIVES_HAND_SPHERE_STATE_COLS,
            &net.e5_primitives_hand_sphere_state_spk,
            &mut net.e5_primitives_hand_sphere_state_acc,
        );
        for r in 0..1 {
            net.lp3_u[46 + r] = net.e5_primitives_hand_sphere_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[54 + r] = net.e5_primitives_hand_sphere_state_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[62 + r] = net.e5_primitives_hand_sphere_state_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[70 + r] = net.e5_primitives_hand_sphere_state_acc[3 + r];
        }
        for r in 0..1 {
            net.lp3_u[78 + r] = net.e5_primitives_hand_sphere_state_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[86 + r] = net.e5_primitives_hand_sphere_state_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[94 + r] = net.e5_primitives_hand_sphere_state_acc[6 + r];
        }
    }
    // primitives.hand[rest].osc.osc (ensemble, 200 neurons)
    {
        net.e6_primitives_hand_rest_osc_osc_in = [0.0; 2];
        for r in 0..2 {
            net.e6_primitives_hand_rest_osc_osc_in[r] += net.lp0_x[18 + r];
        }
        for r in 0..2 {
            net.e6_primitives_hand_rest_osc_osc_in[r] += net.lp0_x[20 + r];
        }
        for r in 0..2 {
            net.e6_primitives_hand_rest_osc_osc_in[r] += net.lp0_x[22 + r];
        }
        unsafe {
            lif_step_encoded(
                &E6_PRIMITIVES_HAND_REST_OSC_OSC_LIF,
                E6_PRIMITIVES_HAND_REST_OSC_OSC_ENC,
                E6_PRIMITIVES_HAND_REST_OSC_OSC_BIAS,
                &net.e6_primitives_hand_rest_osc_osc_in,
                &[],
                &[],
                &mut net.e6_primitives_hand_rest_osc_osc_v,
                &mut net.e6_primitives_hand_rest_osc_osc_r,
                &mut net.e6_primitives_hand_rest_osc_osc_p,
                &mut [],
                &mut net.e6_primitives_hand_rest_osc_osc_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E6_PRIMITIVES_HAND_REST_OSC_OSC_COLS,
            &net.e6_primitives_hand_rest_osc_osc_spk,
            &mut net.e6_primitives_hand_rest_osc_osc_acc,
        );
        for r in 0..2 {
            net.lp0_u[18 + r] = net.e6_primitives_hand_rest_osc_osc_acc[r];
        }
        for r in 0..2 {
            net.lp0_u[20 + r] = net.e6_primitives_hand_rest_osc_osc_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[30 + r] = net.e6_primitives_hand_rest_osc_osc_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[31 + r] = net.e6_primitives_hand_rest_osc_osc_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[32 + r] = net.e6_primitives_hand_rest_osc_osc_acc[6 + r];
        }
    }
    // primitives.hand[rest].state (ensemble, 200 neurons)
    {
        net.e7_primitives_hand_rest_state_in = [0.0; 2];
        for r in 0..2 {
            net.e7_primitives_hand_rest_state_in[r] += net.lp3_x[34 + r];
        }
        for r in 0..2 {
            net.e7_primitives_hand_rest_state_in[r] += net.lp3_x[36 + r];
        }
        unsafe {
            lif_step_encoded(
                &E7_PRIMITIVES_HAND_REST_STATE_LIF,
                E7_PRIMITIVES_HAND_REST_STATE_ENC,
                E7_PRIMITIVES_HAND_REST_STATE_BIAS,
                &net.e7_primitives_hand_rest_state_in,
                &[],
                &[],
                &mut net.e7_primitives_hand_rest_state_v,
                &mut net.e7_primitives_hand_rest_state_r,
                &mut net.e7_primitives_hand_rest_state_p,
                &mut [],
                &mut net.e7_primitives_hand_rest_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E7_PRIMITIVES_HAND_REST_STATE_COLS,
            &net.e7_primitives_hand_rest_state_spk,
            &mut net.e7_primitives_hand_rest_state_acc,
        );
        for r in 0..1 {
            net.lp3_u[47 + r] = net.e7_primitives_hand_rest_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[55 + r] = net.e7_primitives_hand_rest_state_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[63 + r] = net.e7_primitives_hand_rest_state_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[71 + r] = net.e7_primitives_hand_rest_state_acc[3 + r];
        }
        for r in 0..1 {
            net.lp3_u[79 + r] = net.e7_primitives_hand_rest_state_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[87 + r] = net.e7_primitives_hand_rest_state_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[95 + r] = net.e7_primitives_hand_rest_state_acc[6 + r];
        }
    }
    // primitives.finger[thumb].error (ensemble, 200 neurons)
    {
        net.e8_primitives_finger_thumb_error_in = [0.0; 1];
        for r in 0..1 {
            net.e8_primitives_finger_thumb_error_in[r] += net.lp3_x[40 + r];
        }
        for r in 0..1 {
            net.e8_primitives_finger_thumb_error_in[r] += net.lp3_x[41 + r];
        }
        for r in 0..1 {
            net.e8_primitives_finger_thumb_error_in[r] += net.lp3_x[43 + r];
        }
        unsafe {
            lif_step_encoded(
                &E8_PRIMITIVES_FINGER_THUMB_ERROR_LIF,
                E8_PRIMITIVES_FINGER_THUMB_ERROR_ENC,
                E8_PRIMITIVES_FINGER_THUMB_ERROR_BIAS,
                &net.e8_primitives_finger_thumb_error_in,
                E8_PRIMITIVES_FINGER_THUMB_ERROR_GAIN,
                &[net.lp3_x[42]],
                &mut net.e8_primitives_finger_thumb_error_v,
                &mut net.e8_primitives_finger_thumb_error_r,
                &mut net.e8_primitives_finger_thumb_error_p,
                &mut [],
                &mut net.e8_primitives_finger_thumb_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E8_PRIMITIVES_FINGER_THUMB_ERROR_COLS,
            &net.e8_primitives_finger_thumb_error_spk,
            &mut net.e8_primitives_finger_thumb_error_acc,
        );
        for r in 0..1 {
            net.lp0_u[24 + r] = net.e8_primitives_finger_thumb_error_acc[r];
        }
    }
    // primitives.finger[thumb].act (ensemble, 200 neurons)
    {
        net.e9_primitives_finger_thumb_act_in = [0.0; 1];
        for r in 0..1 {
            net.e9_primitives_finger_thumb_act_in[r] += net.lp0_x[24 + r];
        }
        for r in 0..1 {
            net.e9_primitives_finger_thumb_act_in[r] += net.lp0_x[25 + r];
        }
        unsafe {
            lif_step_encoded(
                &E9_PRIMITIVES_FINGER_THUMB_ACT_LIF,
                E9_PRIMITIVES_FINGER_THUMB_ACT_ENC,
                E9_PRIMITIVES_FINGER_THUMB_ACT_BIAS,
                &net.e9_primitives_finger_thumb_act_in,
                &[],
                &[],
                &mut net.e9_primitives_finger_thumb_act_v,
                &mut net.e9_primitives_finger_thumb_act_r,
                &mut net.e9_primitives_finger_thumb_act_p,
                &mut [],
                &mut net.e9_primitives_finger_thumb_act_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E9_PRIMITIVES_FINGER_THUMB_ACT_COLS,
            &net.e9_primitives_finger_thumb_act_spk,
            &mut net.e9_primitives_finger_thumb_act_acc,
        );
        for r in 0..1 {
            net.lp3_u[41 + r] = net.e9_primitives_finger_thumb_act_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[25 + r] = net.e9_primitives_finger_thumb_act_acc[1 + r];
        }
        for r in 0..1 {
            net.lp4_u[r] = net.e9_primitives_finger_thumb_act_acc[2 + r];
        }
    }
    // primitives.finger[thumb_opposition].error (ensemble, 200 neurons)
    {
        net.e10_primitives_finger_thumb_opposition_error_in = [0.0; 1];
        for r in 0..1 {
            net.e10_primitives_finger_thumb_opposition_error_in[r] += net.lp3_x[48 + r];
        }
        for r in 0..1 {
            net.e10_primitives_finger_thumb_opposition_error_in[r] += net.lp3_x[49 + r];
        }
        for r in 0..1 {
            net.e10_primitives_finger_thumb_opposition_error_in[r] += net.lp3_x[51 + r];
        }
        unsafe {
            lif_step_encoded(
                &E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_LIF,
                E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_ENC,
                E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_BIAS,
                &net.e10_primitives_finger_thumb_opposition_error_in,
                E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_GAIN,
                &[net.lp3_x[50]],
                &mut net.e10_primitives_finger_thumb_opposition_error_v,
                &mut net.e10_primitives_finger_thumb_opposition_error_r,
                &mut net.e10_primitives_finger_thumb_opposition_error_p,
                &mut [],
                &mut net.e10_primitives_finger_thumb_opposition_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E10_PRIMITIVES_FINGER_THUMB_OPPOSITION_ERROR_COLS,
            &net.e10_primitives_finger_thumb_opposition_error_spk,
            &mut net.e10_primitives_finger_thumb_opposition_error_acc,
        );
        for r in 0..1 {
            net.lp0_u[26 + r] = net.e10_primitives_finger_thumb_opposition_error_acc[r];
        }
    }
    // primitives.finger[thumb_opposition].act (ensemble, 200 neurons)
    {
        net.e11_primitives_finger_thumb_opposition_act_in = [0.0; 1];
        for r in 0..1 {
            net.e11_primitives_finger_thumb_opposition_act_in[r] += net.lp0_x[26 + r];
        }
        for r in 0..1 {
            net.e11_primitives_finger_thumb_opposition_act_in[r] += net.lp0_x[27 + r];
        }
        unsafe {
            lif_step_encoded(
                &E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_LIF,
                E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_ENC,
                E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_BIAS,
                &net.e11_primitives_finger_thumb_opposition_act_in,
                &[],
                &[],
                &mut net.e11_primitives_finger_thumb_opposition_act_v,
                &mut net.e11_primitives_finger_thumb_opposition_act_r,
                &mut net.e11_primitives_finger_thumb_opposition_act_p,
                &mut [],
                &mut net.e11_primitives_finger_thumb_opposition_act_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E11_PRIMITIVES_FINGER_THUMB_OPPOSITION_ACT_COLS,
            &net.e11_primitives_finger_thumb_opposition_act_spk,
            &mut net.e11_primitives_finger_thumb_opposition_act_acc,
        );
        for r in 0..1 {
            net.lp3_u[49 + r] = net.e11_primitives_finger_thumb_opposition_act_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[27 + r] = net
                .e11_primitives_finger_thumb_opposition_act_acc[1 + r];
        }
        for r in 0..1 {
            net.lp4_u[1 + r] = net.e11_primitives_finger_thumb_opposition_act_acc[2 + r];
        }
    }
    // primitives.finger[index].error (ensemble, 200 neurons)
    {
        net.e12_primitives_finger_index_error_in = [0.0; 1];
        for r in 0..1 {
            net.e12_primitives_finger_index_error_in[r] += net.lp3_x[56 + r];
        }
        for r in 0..1 {
            net.e12_primitives_finger_index_error_in[r] += net.lp3_x[57 + r];
        }
        for r in 0..1 {
            net.e12_primitives_finger_index_error_in[r] += net.lp3_x[59 + r];
        }
        unsafe {
            lif_step_encoded(
                &E12_PRIMITIVES_FINGER_INDEX_ERROR_LIF,
                E12_PRIMITIVES_FINGER_INDEX_ERROR_ENC,
                E12_PRIMITIVES_FINGER_INDEX_ERROR_BIAS,
                &net.e12_primitives_finger_index_error_in,
                E12_PRIMITIVES_FINGER_INDEX_ERROR_GAIN,
                &[net.lp3_x[58]],
                &mut net.e12_primitives_finger_index_error_v,
                &mut net.e12_primitives_finger_index_error_r,
                &mut net.e12_primitives_finger_index_error_p,
                &mut [],
                &mut net.e12_primitives_finger_index_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E12_PRIMITIVES_FINGER_INDEX_ERROR_COLS,
            &net.e12_primitives_finger_index_error_spk,
            &mut net.e12_primitives_finger_index_error_acc,
        );
        for r in 0..1 {
            net.lp0_u[28 + r] = net.e12_primitives_finger_index_error_acc[r];
        }
    }
    // primitives.finger[index].act (ensemble, 200 neurons)
    {
        net.e13_primitives_finger_index_act_in = [0.0; 1];
        for r in 0..1 {
            net.e13_primitives_finger_index_act_in[r] += net.lp0_x[28 + r];
        }
        for r in 0..1 {
            net.e13_primitives_finger_index_act_in[r] += net.lp0_x[29 + r];
        }
        unsafe {
            lif_step_encoded(
                &E13_PRIMITIVES_FINGER_INDEX_ACT_LIF,
                E13_PRIMITIVES_FINGER_INDEX_ACT_ENC,
                E13_PRIMITIVES_FINGER_INDEX_ACT_BIAS,
                &net.e13_primitives_finger_index_act_in,
                &[],
                &[],
                &mut net.e13_primitives_finger_index_act_v,
                &mut net.e13_primitives_finger_index_act_r,
                &mut net.e13_primitives_finger_index_act_p,
                &mut [],
                &mut net.e13_primitives_finger_index_act_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E13_PRIMITIVES_FINGER_INDEX_ACT_COLS,
            &net.e13_primitives_finger_index_act_spk,
            &mut net.e13_primitives_finger_index_act_acc,
        );
        for r in 0..1 {
            net.lp3_u[57 + r] = net.e13_primitives_finger_index_act_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[29 + r] = net.e13_primitives_finger_index_act_acc[1 + r];
        }
        for r in 0..1 {
            net.lp4_u[2 + r] = net.e13_primitives_finger_index_act_acc[2 + r];
        }
        for r in 0..1 {
            net.lp4_u[3 + r] = net.e13_primitives_finger_index_act_acc[3 + r];
        }
    }
    // primitives.finger[middle].error (ensemble, 200 neurons)
    {
        net.e14_primitives_finger_middle_error_in = [0.0; 1];
        for r in 0..1 {
            net.e14_primitives_finger_middle_error_in[r] += net.lp3_x[64 + r];
        }
        for r in 0..1 {
            net.e14_primitives_finger_middle_error_in[r] += net.lp3_x[65 + r];
        }
        for r in 0..1 {
            net.e14_primitives_finger_middle_error_in[r] += net.lp3_x[67 + r];
        }
        unsafe {
            lif_step_encoded(
                &E14_PRIMITIVES_FINGER_MIDDLE_ERROR_LIF,
                E14_PRIMITIVES_FINGER_MIDDLE_ERROR_ENC,
                E14_PRIMITIVES_FINGER_MIDDLE_ERROR_BIAS,
                &net.e14_primitives_finger_middle_error_in,
                E14_PRIMITIVES_FINGER_MIDDLE_ERROR_GAIN,
                &[net.lp3_x[66]],
                &mut net.e14_primitives_finger_middle_error_v,
                &mut net.e14_primitives_finger_middle_error_r,
                &mut net.e14_primitives_finger_middle_error_p,
                &mut [],
                &mut net.e14_primitives_finger_middle_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E14_PRIMITIVES_FINGER_MIDDLE_ERROR_COLS,
            &net.e14_primitives_finger_middle_error_spk,
            &mut net.e14_primitives_finger_middle_error_acc,
        );
        for r in 0..1 {
            net.lp0_u[30 + r] = net.e14_primitives_finger_middle_error_acc[r];
        }
    }
    // primitives.finger[middle].act (ensemble, 200 neurons)
    {
        net.e15_primitives_finger_middle_act_in = [0.0; 1];
        for r in 0..1 {
            net.e15_primitives_finger_middle_act_in[r] += net.lp0_x[30 + r];
        }
        for r in 0..1 {
            net.e15_primitives_finger_middle_act_in[r] += net.lp0_x[31 + r];
        }
        unsafe {
            lif_step_encoded(
                &E15_PRIMITIVES_FINGER_MIDDLE_ACT_LIF,
                E15_PRIMITIVES_FINGER_MIDDLE_ACT_ENC,
                E15_PRIMITIVES_FINGER_MIDDLE_ACT_BIAS,
                &net.e15_primitives_finger_middle_act_in,
                &[],
                &[],
                &mut net.e15_primitives_finger_middle_act_v,
                &mut net.e15_primitives_finger_middle_act_r,
                &mut net.e15_primitives_finger_middle_act_p,
                &mut [],
                &mut net.e15_primitives_finger_middle_act_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E15_PRIMITIVES_FINGER_MIDDLE_ACT_COLS,
            &net.e15_primitives_finger_middle_act_spk,
            &mut net.e15_primitives_finger_middle_act_acc,
        );
        for r in 0..1 {
            net.lp3_u[65 + r] = net.e15_primitives_finger_middle_act_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[31 + r] = net.e15_primitives_finger_middle_act_acc[1 + r];
        }
        for r in 0..1 {
            net.lp4_u[4 + r] = net.e15_primitives_finger_middle_act_acc[2 + r];
        }
        for r in 0..1 {
            net.lp4_u[5 + r] = net.e15_primitives_finger_middle_act_acc[3 + r];
        }
    }
    // primitives.finger[ring].error (ensemble, 200 neurons)
    {
        net.e16_primitives_finger_ring_error_in = [0.0; 1];
        for r in 0..1 {
            net.e16_primitives_finger_ring_error_in[r] += net.lp3_x[72 + r];
        }
        for r in 0..1 {
            net.e16_primitives_finger_ring_error_in[r] += net.lp3_x[73 + r];
        }
        for r in 0..1 {
            net.e16_primitives_finger_ring_error_in[r] += net.lp3_x[75 + r];
        }
        unsafe {
            lif_step_encoded(
                &E16_PRIMITIVES_FINGER_RING_ERROR_LIF,
                E16_PRIMITIVES_FINGER_RING_ERROR_ENC,
                E16_PRIMITIVES_FINGER_RING_ERROR_BIAS,
                &net.e16_primitives_finger_ring_error_in,
                E16_PRIMITIVES_FINGER_RING_ERROR_GAIN,
                &[net.lp3_x[74]],
                &mut net.e16_primitives_finger_ring_error_v,
                &mut net.e16_primitives_finger_ring_error_r,
                &mut net.e16_primitives_finger_ring_error_p,
                &mut [],
                &mut net.e16_primitives_finger_ring_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E16_PRIMITIVES_FINGER_RING_ERROR_COLS,
            &net.e16_primitives_finger_ring_error_spk,
            &mut net.e16_primitives_finger_ring_error_acc,
        );
        for r in 0..1 {
            net.lp0_u[32 + r] = net.e16_primitives_finger_ring_error_acc[r];
        }
    }
    // primitives.finger[ring].act (ensemble, 200 neurons)
    {
        net.e17_primitives_finger_ring_act_in = [0.0; 1];
        for r in 0..1 {
            net.e17_primitives_finger_ring_act_in[r] += net.lp0_x[32 + r];
        }
        for r in 0..1 {
            net.e17_primitives_finger_ring_act_in[r] += net.lp0_x[33 + r];
        }
        unsafe {
            lif_step_encoded(
                &E17_PRIMITIVES_FINGER_RING_ACT_LIF,
                E17_PRIMITIVES_FINGER_RING_ACT_ENC,
                E17_PRIMITIVES_FINGER_RING_ACT_BIAS,
                &net.e17_primitives_finger_ring_act_in,
                &[],
                &[],
                &mut net.e17_primitives_finger_ring_act_v,
                &mut net.e17_primitives_finger_ring_act_r,
                &mut net.e17_primitives_finger_ring_act_p,
                &mut [],
                &mut net.e17_primitives_finger_ring_act_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E17_PRIMITIVES_FINGER_RING_ACT_COLS,
            &net.e17_primitives_finger_ring_act_spk,
            &mut net.e17_primitives_finger_ring_act_acc,
        );
        for r in 0..1 {
            net.lp3_u[73 + r] = net.e17_primitives_finger_ring_act_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[33 + r] = net.e17_primitives_finger_ring_act_acc[1 + r];
        }
        for r in 0..1 {
            net.lp4_u[6 + r] = net.e17_primitives_finger_ring_act_acc[2 + r];
        }
    }
    // primitives.finger[pinky].error (ensemble, 200 neurons)
    {
        net.e18_primitives_finger_pinky_error_in = [0.0; 1];
        for r in 0..1 {
            net.e18_primitives_finger_pinky_error_in[r] += net.lp3_x[80 + r];
        }
        for r in 0..1 {
            net.e18_primitives_finger_pinky_error_in[r] += net.lp3_x[81 + r];
        }
        for r in 0..1 {
            net.e18_primitives_finger_pinky_error_in[r] += net.lp3_x[83 + r];
        }
        unsafe {
            lif_step_encoded(
                &E18_PRIMITIVES_FINGER_PINKY_ERROR_LIF,
                E18_PRIMITIVES_FINGER_PINKY_ERROR_ENC,
                E18_PRIMITIVES_FINGER_PINKY_ERROR_BIAS,
                &net.e18_primitives_finger_pinky_error_in,
                E18_PRIMITIVES_FINGER_PINKY_ERROR_GAIN,
                &[net.lp3_x[82]],
                &mut net.e18_primitives_finger_pinky_error_v,
                &mut net.e18_primitives_finger_pinky_error_r,
                &mut net.e18_primitives_finger_pinky_error_p,
                &mut [],
                &mut net.e18_primitives_finger_pinky_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E18_PRIMITIVES_FINGER_PINKY_ERROR_COLS,
            &net.e18_primitives_finger_pinky_error_spk,
            &mut net.e18_primitives_finger_pinky_error_acc,
        );
        for r in 0..1 {
            net.lp0_u[34 + r] = net.e18_primitives_finger_pinky_error_acc[r];
        }
    }
    // primitives.finger[pinky].act (ensemble, 200 neurons)
    {
        net.e19_primitives_finger_pinky_act_in = [0.0; 1];
        for r in 0..1 {
            net.e19_primitives_finger_pinky_act_in[r] += net.lp0_x[34 + r];
        }
        for r in 0..1 {
            net.e19_primitives_finger_pinky_act_in[r] += net.lp0_x[35 + r];
        }
        unsafe {
            lif_step_encoded(
                &E19_PRIMITIVES_FINGER_PINKY_ACT_LIF,
                E19_PRIMITIVES_FINGER_PINKY_ACT_ENC,
                E19_PRIMITIVES_FINGER_PINKY_ACT_BIAS,
                &net.e19_primitives_finger_pinky_act_in,
                &[],
                &[],
                &mut net.e19_primitives_finger_pinky_act_v,
                &mut net.e19_primitives_finger_pinky_act_r,
                &mut net.e19_primitives_finger_pinky_act_p,
                &mut [],
                &mut net.e19_primitives_finger_pinky_act_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E19_PRIMITIVES_FINGER_PINKY_ACT_COLS,
            &net.e19_primitives_finger_pinky_act_spk,
            &mut net.e19_primitives_finger_pinky_act_acc,
        );
        for r in 0..1 {
            net.lp3_u[81 + r] = net.e19_primitives_finger_pinky_act_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[35 + r] = net.e19_primitives_finger_pinky_act_acc[1 + r];
        }
        for r in 0..1 {
            net.lp4_u[7 + r] = net.e19_primitives_finger_pinky_act_acc[2 + r];
        }
    }
    // primitives.finger[finger_spread].error (ensemble, 200 neurons)
    {
        net.e20_primitives_finger_finger_spread_error_in = [0.0; 1];
        for r in 0..1 {
            net.e20_primitives_finger_finger_spread_error_in[r] += net.lp3_x[88 + r];
        }
        for r in 0..1 {
            net.e20_primitives_finger_finger_spread_error_in[r] += net.lp3_x[89 + r];
        }
        for r in 0..1 {
            net.e20_primitives_finger_finger_spread_error_in[r] += net.lp3_x[91 + r];
        }
        unsafe {
            lif_step_encoded(
                &E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_LIF,
                E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_ENC,
                E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_BIAS,
                &net.e20_primitives_finger_finger_spread_error_in,
                E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_GAIN,
                &[net.lp3_x[90]],
                &mut net.e20_primitives_finger_finger_spread_error_v,
                &mut net.e20_primitives_finger_finger_spread_error_r,
                &mut net.e20_primitives_finger_finger_spread_error_p,
                &mut [],
                &mut net.e20_primitives_finger_finger_spread_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E20_PRIMITIVES_FINGER_FINGER_SPREAD_ERROR_COLS,
            &net.e20_primitives_finger_finger_spread_error_spk,
            &mut net.e20_primitives_finger_finger_spread_error_acc,
        );
        for r in 0..1 {
            net.lp0_u[36 + r] = net.e20_primitives_finger_finger_spread_error_acc[r];
        }
    }
    // primitives.finger[finger_spread].act (ensemble, 200 neurons)
    {
        net.e21_primitives_finger_finger_spread_act_in = [0.0; 1];
        for r in 0..1 {
            net.e21_primitives_finger_finger_spread_act_in[r] += net.lp0_x[36 + r];
        }
        for r in 0..1 {
            net.e21_primitives_finger_finger_spread_act_in[r] += net.lp0_x[37 + r];
        }
        unsafe {
            lif_step_encoded(
                &E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_LIF,
                E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_ENC,
                E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_BIAS,
                &net.e21_primitives_finger_finger_spread_act_in,
                &[],
                &[],
                &mut net.e21_primitives_finger_finger_spread_act_v,
                &mut net.e21_primitives_finger_finger_spread_act_r,
                &mut net.e21_primitives_finger_finger_spread_act_p,
                &mut [],
                &mut net.e21_primitives_finger_finger_spread_act_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E21_PRIMITIVES_FINGER_FINGER_SPREAD_ACT_COLS,
            &net.e21_primitives_finger_finger_spread_act_spk,
            &mut net.e21_primitives_finger_finger_spread_act_acc,
        );
        for r in 0..1 {
            net.lp3_u[89 + r] = net.e21_primitives_finger_finger_spread_act_acc[r];
        }
        for r in 0..1 {
            net.lp0_u[37 + r] = net.e21_primitives_finger_finger_spread_act_acc[1 + r];
        }
        for r in 0..1 {
            net.lp4_u[8 + r] = net.e21_primitives_finger_finger_spread_act_acc[2 + r];
        }
    }
    // reflexes.opening (ensemble, 350 neurons)
    {
        net.e22_reflexes_opening_in = [0.0; 1];
        for r in 0..1 {
            net.e22_reflexes_opening_in[r] += net.lp3_x[96 + r];
        }
        for r in 0..1 {
            net.e22_reflexes_opening_in[r] += net.lp3_x[97 + r];
        }
        for r in 0..1 {
            net.e22_reflexes_opening_in[r] += net.lp3_x[98 + r];
        }
        for r in 0..1 {
            net.e22_reflexes_opening_in[r] += net.lp3_x[99 + r];
        }
        unsafe {
            lif_step_encoded(
                &E22_REFLEXES_OPENING_LIF,
                E22_REFLEXES_OPENING_ENC,
                E22_REFLEXES_OPENING_BIAS,
                &net.e22_reflexes_opening_in,
                &[],
                &[],
                &mut net.e22_reflexes_opening_v,
                &mut net.e22_reflexes_opening_r,
                &mut net.e22_reflexes_opening_p,
                &mut [],
                &mut net.e22_reflexes_opening_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E22_REFLEXES_OPENING_COLS,
            &net.e22_reflexes_opening_spk,
            &mut net.e22_reflexes_opening_acc,
        );
        for r in 0..1 {
            net.lp3_u[100 + r] = net.e22_reflexes_opening_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[101 + r] = net.e22_reflexes_opening_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[102 + r] = net.e22_reflexes_opening_acc[2 + r];
        }
        for r in 0..1 {
            net.lp3_u[103 + r] = net.e22_reflexes_opening_acc[3 + r];
        }
        for r in 0..1 {
            net.lp3_u[104 + r] = net.e22_reflexes_opening_acc[4 + r];
        }
        for r in 0..1 {
            net.lp3_u[105 + r] = net.e22_reflexes_opening_acc[5 + r];
        }
        for r in 0..1 {
            net.lp3_u[106 + r] = net.e22_reflexes_opening_acc[6 + r];
        }
        for r in 0..1 {
            net.lp3_u[118 + r] = net.e22_reflexes_opening_acc[7 + r];
        }
        for r in 0..1 {
            net.lp3_u[131 + r] = net.e22_reflexes_opening_acc[8 + r];
        }
        for r in 0..1 {
            net.lp3_u[144 + r] = net.e22_reflexes_opening_acc[9 + r];
        }
        for r in 0..1 {
            net.lp3_u[157 + r] = net.e22_reflexes_opening_acc[10 + r];
        }
        for r in 0..1 {
            net.lp3_u[170 + r] = net.e22_reflexes_opening_acc[11 + r];
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].motion (ensemble, 400 neurons)
    {
        net.e23_reflexes_contact_right_hand_thumb_flexion_motion_in = [0.0; 2];
        for r in 0..2 {
            net.e23_reflexes_contact_right_hand_thumb_flexion_motion_in[r]
                += net.lp3_x[107 + r];
        }
        for r in 0..2 {
            net.e23_reflexes_contact_right_hand_thumb_flexion_motion_in[r]
                += net
                    .c143_reflexes_contact_right_hand_thumb_flexion_motion_reflexes_contact_right_hand_thumb_flexion_motion_line
                    .read()[r];
        }
        unsafe {
            lif_step_encoded(
                &E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_LIF,
                E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_ENC,
                E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_BIAS,
                &net.e23_reflexes_contact_right_hand_thumb_flexion_motion_in,
                &[],
                &[],
                &mut net.e23_reflexes_contact_right_hand_thumb_flexion_motion_v,
                &mut net.e23_reflexes_contact_right_hand_thumb_flexion_motion_r,
                &mut net.e23_reflexes_contact_right_hand_thumb_flexion_motion_p,
                &mut [],
                &mut net.e23_reflexes_contact_right_hand_thumb_flexion_motion_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E23_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_MOTION_COLS,
            &net.e23_reflexes_contact_right_hand_thumb_flexion_motion_spk,
            &mut net.e23_reflexes_contact_right_hand_thumb_flexion_motion_acc,
        );
        for r in 0..2 {
            net.lp3_u[109 + r] = net
                .e23_reflexes_contact_right_hand_thumb_flexion_motion_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[112 + r] = net
                .e23_reflexes_contact_right_hand_thumb_flexion_motion_acc[2 + r];
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].inter (ensemble, 200 neurons)
    {
        net.e24_reflexes_contact_right_hand_thumb_flexion_inter_in = [0.0; 1];
        for r in 0..1 {
            net.e24_reflexes_contact_right_hand_thumb_flexion_inter_in[r]
                += net.lp5_x[r];
        }
        for r in 0..1 {
            net.e24_reflexes_contact_right_hand_thumb_flexion_inter_in[r]
                += net.lp3_x[111 + r];
        }
        unsafe {
            lif_step_encoded(
                &E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_LIF,
                E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_ENC,
                E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_BIAS,
                &net.e24_reflexes_contact_right_hand_thumb_flexion_inter_in,
                E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_GAIN,
                &[net.lp3_x[113], net.lp3_x[114]],
                &mut net.e24_reflexes_contact_right_hand_thumb_flexion_inter_v,
                &mut net.e24_reflexes_contact_right_hand_thumb_flexion_inter_r,
                &mut net.e24_reflexes_contact_right_hand_thumb_flexion_inter_p,
                &mut [],
                &mut net.e24_reflexes_contact_right_hand_thumb_flexion_inter_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E24_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_INTER_COLS,
            &net.e24_reflexes_contact_right_hand_thumb_flexion_inter_spk,
            &mut net.e24_reflexes_contact_right_hand_thumb_flexion_inter_acc,
        );
        for r in 0..1 {
            net.lp3_u[115 + r] = net
                .e24_reflexes_contact_right_hand_thumb_flexion_inter_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Thumb_Flexion].speed (ensemble, 100 neurons)
    {
        net.e25_reflexes_contact_right_hand_thumb_flexion_speed_in = [0.0; 1];
        for r in 0..1 {
            net.e25_reflexes_contact_right_hand_thumb_flexion_speed_in[r]
                += net.lp3_x[112 + r];
        }
        unsafe {
            lif_step_encoded(
                &E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_LIF,
                E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_ENC,
                E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_BIAS,
                &net.e25_reflexes_contact_right_hand_thumb_flexion_speed_in,
                &[],
                &[],
                &mut net.e25_reflexes_contact_right_hand_thumb_flexion_speed_v,
                &mut net.e25_reflexes_contact_right_hand_thumb_flexion_speed_r,
                &mut net.e25_reflexes_contact_right_hand_thumb_flexion_speed_p,
                &mut [],
                &mut net.e25_reflexes_contact_right_hand_thumb_flexion_speed_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E25_REFLEXES_CONTACT_RIGHT_HAND_THUMB_FLEXION_SPEED_COLS,
            &net.e25_reflexes_contact_right_hand_thumb_flexion_speed_spk,
            &mut net.e25_reflexes_contact_right_hand_thumb_flexion_speed_acc,
        );
        for r in 0..1 {
            net.lp3_u[113 + r] = net
                .e25_reflexes_contact_right_hand_thumb_flexion_speed_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].motion (ensemble, 400 neurons)
    {
        net.e26_reflexes_contact_right_hand_index_finger_distal_motion_in = [0.0; 2];
        for r in 0..2 {
            net.e26_reflexes_contact_right_hand_index_finger_distal_motion_in[r]
                += net.lp3_x[120 + r];
        }
        for r in 0..2 {
            net.e26_reflexes_contact_right_hand_index_finger_distal_motion_in[r]
                += net
                    .c155_reflexes_contact_right_hand_index_finger_distal_motion_reflexes_contact_right_hand_index_finger_distal_motion_line
                    .read()[r];
        }
        unsafe {
            lif_step_encoded(
                &E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_LIF,
                E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_ENC,
                E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_BIAS,
                &net.e26_reflexes_contact_right_hand_index_finger_distal_motion_in,
                &[],
                &[],
                &mut net.e26_reflexes_contact_right_hand_index_finger_distal_motion_v,
                &mut net.e26_reflexes_contact_right_hand_index_finger_distal_motion_r,
                &mut net.e26_reflexes_contact_right_hand_index_finger_distal_motion_p,
                &mut [],
                &mut net.e26_reflexes_contact_right_hand_index_finger_distal_motion_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E26_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_MOTION_COLS,
            &net.e26_reflexes_contact_right_hand_index_finger_distal_motion_spk,
            &mut net.e26_reflexes_contact_right_hand_index_finger_distal_motion_acc,
        );
        for r in 0..2 {
            net.lp3_u[122 + r] = net
                .e26_reflexes_contact_right_hand_index_finger_distal_motion_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[125 + r] = net
                .e26_reflexes_contact_right_hand_index_finger_distal_motion_acc[2 + r];
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].inter (ensemble, 200 neurons)
    {
        net.e27_reflexes_contact_right_hand_index_finger_distal_inter_in = [0.0; 1];
        for r in 0..1 {
            net.e27_reflexes_contact_right_hand_index_finger_distal_inter_in[r]
                += net.lp5_x[1 + r];
        }
        for r in 0..1 {
            net.e27_reflexes_contact_right_hand_index_finger_distal_inter_in[r]
                += net.lp3_x[124 + r];
        }
        unsafe {
            lif_step_encoded(
                &E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_LIF,
                E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_ENC,
                E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_BIAS,
                &net.e27_reflexes_contact_right_hand_index_finger_distal_inter_in,
                E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_GAIN,
                &[net.lp3_x[126], net.lp3_x[127]],
                &mut net.e27_reflexes_contact_right_hand_index_finger_distal_inter_v,
                &mut net.e27_reflexes_contact_right_hand_index_finger_distal_inter_r,
                &mut net.e27_reflexes_contact_right_hand_index_finger_distal_inter_p,
                &mut [],
                &mut net.e27_reflexes_contact_right_hand_index_finger_distal_inter_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E27_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_INTER_COLS,
            &net.e27_reflexes_contact_right_hand_index_finger_distal_inter_spk,
            &mut net.e27_reflexes_contact_right_hand_index_finger_distal_inter_acc,
        );
        for r in 0..1 {
            net.lp3_u[128 + r] = net
                .e27_reflexes_contact_right_hand_index_finger_distal_inter_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Distal].speed (ensemble, 100 neurons)
    {
        net.e28_reflexes_contact_right_hand_index_finger_distal_speed_in = [0.0; 1];
        for r in 0..1 {
            net.e28_reflexes_contact_right_hand_index_finger_distal_speed_in[r]
                += net.lp3_x[125 + r];
        }
        unsafe {
            lif_step_encoded(
                &E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_LIF,
                E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_ENC,
                E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_BIAS,
                &net.e28_reflexes_contact_right_hand_index_finger_distal_speed_in,
                &[],
                &[],
                &mut net.e28_reflexes_contact_right_hand_index_finger_distal_speed_v,
                &mut net.e28_reflexes_contact_right_hand_index_finger_distal_speed_r,
                &mut net.e28_reflexes_contact_right_hand_index_finger_distal_speed_p,
                &mut [],
                &mut net.e28_reflexes_contact_right_hand_index_finger_distal_speed_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E28_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_DISTAL_SPEED_COLS,
            &net.e28_reflexes_contact_right_hand_index_finger_distal_speed_spk,
            &mut net.e28_reflexes_contact_right_hand_index_finger_distal_speed_acc,
        );
        for r in 0..1 {
            net.lp3_u[126 + r] = net
                .e28_reflexes_contact_right_hand_index_finger_distal_speed_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].motion (ensemble, 400 neurons)
    {
        net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_in = [0.0; 2];
        for r in 0..2 {
            net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_in[r]
                += net.lp3_x[133 + r];
        }
        for r in 0..2 {
            net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_in[r]
                += net
                    .c167_reflexes_contact_right_hand_index_finger_proximal_motion_reflexes_contact_right_hand_index_finger_proximal_motion_line
                    .read()[r];
        }
        unsafe {
            lif_step_encoded(
                &E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_LIF,
                E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_ENC,
                E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_BIAS,
                &net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_in,
                &[],
                &[],
                &mut net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_v,
                &mut net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_r,
                &mut net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_p,
                &mut [],
                &mut net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E29_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_MOTION_COLS,
            &net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_spk,
            &mut net.e29_reflexes_contact_right_hand_index_finger_proximal_motion_acc,
        );
        for r in 0..2 {
            net.lp3_u[135 + r] = net
                .e29_reflexes_contact_right_hand_index_finger_proximal_motion_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[138 + r] = net
                .e29_reflexes_contact_right_hand_index_finger_proximal_motion_acc[2 + r];
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].inter (ensemble, 200 neurons)
    {
        net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_in = [0.0; 1];
        for r in 0..1 {
            net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_in[r]
                += net.lp5_x[2 + r];
        }
        for r in 0..1 {
            net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_in[r]
                += net.lp3_x[137 + r];
        }
        unsafe {
            lif_step_encoded(
                &E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_LIF,
                E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_ENC,
                E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_BIAS,
                &net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_in,
                E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_GAIN,
                &[net.lp3_x[139], net.lp3_x[140]],
                &mut net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_v,
                &mut net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_r,
                &mut net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_p,
                &mut [],
                &mut net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E30_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INTER_COLS,
            &net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_spk,
            &mut net.e30_reflexes_contact_right_hand_index_finger_proximal_inter_acc,
        );
        for r in 0..1 {
            net.lp3_u[141 + r] = net
                .e30_reflexes_contact_right_hand_index_finger_proximal_inter_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Index_Finger_Proximal].speed (ensemble, 100 neurons)
    {
        net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_in = [0.0; 1];
        for r in 0..1 {
            net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_in[r]
                += net.lp3_x[138 + r];
        }
        unsafe {
            lif_step_encoded(
                &E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_LIF,
                E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_ENC,
                E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_BIAS,
                &net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_in,
                &[],
                &[],
                &mut net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_v,
                &mut net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_r,
                &mut net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_p,
                &mut [],
                &mut net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E31_REFLEXES_CONTACT_RIGHT_HAND_INDEX_FINGER_PROXIMAL_SPEED_COLS,
            &net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_spk,
            &mut net.e31_reflexes_contact_right_hand_index_finger_proximal_speed_acc,
        );
        for r in 0..1 {
            net.lp3_u[139 + r] = net
                .e31_reflexes_contact_right_hand_index_finger_proximal_speed_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].motion (ensemble, 400 neurons)
    {
        net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_in = [0.0; 2];
        for r in 0..2 {
            net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_in[r]
                += net.lp3_x[146 + r];
        }
        for r in 0..2 {
            net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_in[r]
                += net
                    .c179_reflexes_contact_right_hand_middle_finger_proximal_motion_reflexes_contact_right_hand_middle_finger_proximal_motion_line
                    .read()[r];
        }
        unsafe {
            lif_step_encoded(
                &E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_LIF,
                E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_ENC,
                E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_BIAS,
                &net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_in,
                &[],
                &[],
                &mut net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_v,
                &mut net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_r,
                &mut net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_p,
                &mut [],
                &mut net
                    .e32_reflexes_contact_right_hand_middle_finger_proximal_motion_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E32_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_MOTION_COLS,
            &net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_spk,
            &mut net.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_acc,
        );
        for r in 0..2 {
            net.lp3_u[148 + r] = net
                .e32_reflexes_contact_right_hand_middle_finger_proximal_motion_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[151 + r] = net
                .e32_reflexes_contact_right_hand_middle_finger_proximal_motion_acc[2
                + r];
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].inter (ensemble, 200 neurons)
    {
        net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_in = [0.0; 1];
        for r in 0..1 {
            net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_in[r]
                += net.lp5_x[3 + r];
        }
        for r in 0..1 {
            net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_in[r]
                += net.lp3_x[150 + r];
        }
        unsafe {
            lif_step_encoded(
                &E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_LIF,
                E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_ENC,
                E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_BIAS,
                &net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_in,
                E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_GAIN,
                &[net.lp3_x[152], net.lp3_x[153]],
                &mut net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_v,
                &mut net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_r,
                &mut net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_p,
                &mut [],
                &mut net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E33_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INTER_COLS,
            &net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_spk,
            &mut net.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_acc,
        );
        for r in 0..1 {
            net.lp3_u[154 + r] = net
                .e33_reflexes_contact_right_hand_middle_finger_proximal_inter_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Proximal].speed (ensemble, 100 neurons)
    {
        net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_in = [0.0; 1];
        for r in 0..1 {
            net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_in[r]
                += net.lp3_x[151 + r];
        }
        unsafe {
            lif_step_encoded(
                &E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_LIF,
                E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_ENC,
                E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_BIAS,
                &net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_in,
                &[],
                &[],
                &mut net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_v,
                &mut net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_r,
                &mut net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_p,
                &mut [],
                &mut net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E34_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_SPEED_COLS,
            &net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_spk,
            &mut net.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_acc,
        );
        for r in 0..1 {
            net.lp3_u[152 + r] = net
                .e34_reflexes_contact_right_hand_middle_finger_proximal_speed_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].motion (ensemble, 400 neurons)
    {
        net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_in = [0.0; 2];
        for r in 0..2 {
            net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_in[r]
                += net.lp3_x[159 + r];
        }
        for r in 0..2 {
            net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_in[r]
                += net
                    .c191_reflexes_contact_right_hand_middle_finger_distal_motion_reflexes_contact_right_hand_middle_finger_distal_motion_line
                    .read()[r];
        }
        unsafe {
            lif_step_encoded(
                &E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_LIF,
                E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_ENC,
                E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_BIAS,
                &net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_in,
                &[],
                &[],
                &mut net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_v,
                &mut net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_r,
                &mut net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_p,
                &mut [],
                &mut net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E35_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_MOTION_COLS,
            &net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_spk,
            &mut net.e35_reflexes_contact_right_hand_middle_finger_distal_motion_acc,
        );
        for r in 0..2 {
            net.lp3_u[161 + r] = net
                .e35_reflexes_contact_right_hand_middle_finger_distal_motion_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[164 + r] = net
                .e35_reflexes_contact_right_hand_middle_finger_distal_motion_acc[2 + r];
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].inter (ensemble, 200 neurons)
    {
        net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_in = [0.0; 1];
        for r in 0..1 {
            net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_in[r]
                += net.lp5_x[4 + r];
        }
        for r in 0..1 {
            net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_in[r]
                += net.lp3_x[163 + r];
        }
        unsafe {
            lif_step_encoded(
                &E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_LIF,
                E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_ENC,
                E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_BIAS,
                &net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_in,
                E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_GAIN,
                &[net.lp3_x[165], net.lp3_x[166]],
                &mut net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_v,
                &mut net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_r,
                &mut net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_p,
                &mut [],
                &mut net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E36_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INTER_COLS,
            &net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_spk,
            &mut net.e36_reflexes_contact_right_hand_middle_finger_distal_inter_acc,
        );
        for r in 0..1 {
            net.lp3_u[167 + r] = net
                .e36_reflexes_contact_right_hand_middle_finger_distal_inter_acc[r];
        }
    }
    // reflexes.contact[Right_Hand_Middle_Finger_Distal].speed (ensemble, 100 neurons)
    {
        net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_in = [0.0; 1];
        for r in 0..1 {
            net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_in[r]
                += net.lp3_x[164 + r];
        }
        unsafe {
            lif_step_encoded(
                &E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_LIF,
                E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_ENC,
                E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_BIAS,
                &net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_in,
                &[],
                &[],
                &mut net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_v,
                &mut net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_r,
                &mut net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_p,
                &mut [],
                &mut net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E37_REFLEXES_CONTACT_RIGHT_HAND_MIDDLE_FINGER_DISTAL_SPEED_COLS,
            &net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_spk,
            &mut net.e37_reflexes_contact_right_hand_middle_finger_distal_speed_acc,
        );
        for r in 0..1 {
            net.lp3_u[165 + r] = net
                .e37_reflexes_contact_right_hand_middle_finger_distal_speed_acc[r];
        }
    }
    // reflexes.gate[Right_Hand_Thumb_Flexion].inhib (ensemble, 200 neurons)
    {
        net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_in = [0.0; 1];
        for r in 0..1 {
            net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_in[r]
                += net.lp3_x[172 + r];
        }
        unsafe {
            lif_step_encoded(
                &E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_LIF,
                E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_ENC,
                E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_BIAS,
                &net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_in,
                E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_GAIN,
                &[net.lp3_x[173]],
                &mut net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_v,
                &mut net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_r,
                &mut net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_p,
                &mut [],
                &mut net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E38_REFLEXES_GATE_RIGHT_HAND_THUMB_FLEXION_INHIB_COLS,
            &net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_spk,
            &mut net.e38_reflexes_gate_right_hand_thumb_flexion_inhib_acc,
        );
        for r in 0..1 {
            net.lp3_u[174 + r] = net
                .e38_reflexes_gate_right_hand_thumb_flexion_inhib_acc[r];
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].error (ensemble, 500 neurons)
    {
        net.e39_reflexes_control_right_hand_thumb_flexion_error_in = [0.0; 1];
        for r in 0..1 {
            net.e39_reflexes_control_right_hand_thumb_flexion_error_in[r]
                += net.lp3_x[176 + r];
        }
        for r in 0..1 {
            net.e39_reflexes_control_right_hand_thumb_flexion_error_in[r]
                += net.lp3_x[177 + r];
        }
        unsafe {
            lif_step_encoded(
                &E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_LIF,
                E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_ENC,
                E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_BIAS,
                &net.e39_reflexes_control_right_hand_thumb_flexion_error_in,
                E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_GAIN,
                &[net.lp3_x[188]],
                &mut net.e39_reflexes_control_right_hand_thumb_flexion_error_v,
                &mut net.e39_reflexes_control_right_hand_thumb_flexion_error_r,
                &mut net.e39_reflexes_control_right_hand_thumb_flexion_error_p,
                &mut [],
                &mut net.e39_reflexes_control_right_hand_thumb_flexion_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E39_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_ERROR_COLS,
            &net.e39_reflexes_control_right_hand_thumb_flexion_error_spk,
            &mut net.e39_reflexes_control_right_hand_thumb_flexion_error_acc,
        );
        for r in 0..1 {
            net.lp3_u[180 + r] = net
                .e39_reflexes_control_right_hand_thumb_flexion_error_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[183 + r] = net
                .e39_reflexes_control_right_hand_thumb_flexion_error_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[184 + r] = net
                .e39_reflexes_control_right_hand_thumb_flexion_error_acc[2 + r];
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_fast.state (ensemble, 1000 neurons)
    {
        net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_in = [0.0; 1];
        for r in 0..1 {
            net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_in[r]
                += net.lp2_x[4 + r];
        }
        for r in 0..1 {
            net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_in[r]
                += net.lp2_x[5 + r];
        }
        unsafe {
            lif_step_encoded(
                &E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_LIF,
                E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_ENC,
                E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_BIAS,
                &net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_in,
                E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_GAIN,
                &[net.lp3_x[178]],
                &mut net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_v,
                &mut net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_r,
                &mut net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_p,
                &mut [],
                &mut net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E40_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_FAST_STATE_COLS,
            &net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_spk,
            &mut net.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_acc,
        );
        for r in 0..1 {
            net.lp2_u[5 + r] = net
                .e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[179 + r] = net
                .e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_acc[1 + r];
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].i_slow.state (ensemble, 1200 neurons)
    {
        net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_in = [0.0; 1];
        for r in 0..1 {
            net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_in[r]
                += net.lp6_x[r];
        }
        for r in 0..1 {
            net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_in[r]
                += net.lp6_x[1 + r];
        }
        unsafe {
            lif_step_encoded(
                &E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_LIF,
                E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_ENC,
                E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_BIAS,
                &net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_in,
                E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_GAIN,
                &[net.lp3_x[181]],
                &mut net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_v,
                &mut net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_r,
                &mut net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_p,
                &mut [],
                &mut net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E41_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_I_SLOW_STATE_COLS,
            &net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_spk,
            &mut net.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_acc,
        );
        for r in 0..1 {
            net.lp6_u[1 + r] = net
                .e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[182 + r] = net
                .e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_acc[1 + r];
        }
    }
    // reflexes.control[Right_Hand_Thumb_Flexion].out (ensemble, 470 neurons)
    {
        net.e42_reflexes_control_right_hand_thumb_flexion_out_in = [0.0; 1];
        for r in 0..1 {
            net.e42_reflexes_control_right_hand_thumb_flexion_out_in[r]
                += net.lp3_x[184 + r];
        }
        for r in 0..1 {
            net.e42_reflexes_control_right_hand_thumb_flexion_out_in[r]
                += net.lp3_x[185 + r];
        }
        for r in 0..1 {
            net.e42_reflexes_control_right_hand_thumb_flexion_out_in[r]
                += net.lp3_x[186 + r];
        }
        unsafe {
            lif_step_encoded(
                &E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_LIF,
                E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_ENC,
                E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_BIAS,
                &net.e42_reflexes_control_right_hand_thumb_flexion_out_in,
                E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_GAIN,
                &[net.lp3_x[191]],
                &mut net.e42_reflexes_control_right_hand_thumb_flexion_out_v,
                &mut net.e42_reflexes_control_right_hand_thumb_flexion_out_r,
                &mut net.e42_reflexes_control_right_hand_thumb_flexion_out_p,
                &mut [],
                &mut net.e42_reflexes_control_right_hand_thumb_flexion_out_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E42_REFLEXES_CONTROL_RIGHT_HAND_THUMB_FLEXION_OUT_COLS,
            &net.e42_reflexes_control_right_hand_thumb_flexion_out_spk,
            &mut net.e42_reflexes_control_right_hand_thumb_flexion_out_acc,
        );
        for r in 0..1 {
            net.lp3_u[187 + r] = net
                .e42_reflexes_control_right_hand_thumb_flexion_out_acc[r];
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Distal].inhib (ensemble, 200 neurons)
    {
        net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_in = [0.0; 1];
        for r in 0..1 {
            net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_in[r]
                += net.lp3_x[195 + r];
        }
        unsafe {
            lif_step_encoded(
                &E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_LIF,
                E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_ENC,
                E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_BIAS,
                &net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_in,
                E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_GAIN,
                &[net.lp3_x[196]],
                &mut net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_v,
                &mut net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_r,
                &mut net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_p,
                &mut [],
                &mut net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E43_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_DISTAL_INHIB_COLS,
            &net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_spk,
            &mut net.e43_reflexes_gate_right_hand_index_finger_distal_inhib_acc,
        );
        for r in 0..1 {
            net.lp3_u[197 + r] = net
                .e43_reflexes_gate_right_hand_index_finger_distal_inhib_acc[r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].error (ensemble, 500 neurons)
    {
        net.e44_reflexes_control_right_hand_index_finger_distal_error_in = [0.0; 1];
        for r in 0..1 {
            net.e44_reflexes_control_right_hand_index_finger_distal_error_in[r]
                += net.lp3_x[200 + r];
        }
        for r in 0..1 {
            net.e44_reflexes_control_right_hand_index_finger_distal_error_in[r]
                += net.lp3_x[201 + r];
        }
        unsafe {
            lif_step_encoded(
                &E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_LIF,
                E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_ENC,
                E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_BIAS,
                &net.e44_reflexes_control_right_hand_index_finger_distal_error_in,
                E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_GAIN,
                &[net.lp3_x[212]],
                &mut net.e44_reflexes_control_right_hand_index_finger_distal_error_v,
                &mut net.e44_reflexes_control_right_hand_index_finger_distal_error_r,
                &mut net.e44_reflexes_control_right_hand_index_finger_distal_error_p,
                &mut [],
                &mut net.e44_reflexes_control_right_hand_index_finger_distal_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E44_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_ERROR_COLS,
            &net.e44_reflexes_control_right_hand_index_finger_distal_error_spk,
            &mut net.e44_reflexes_control_right_hand_index_finger_distal_error_acc,
        );
        for r in 0..1 {
            net.lp3_u[204 + r] = net
                .e44_reflexes_control_right_hand_index_finger_distal_error_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[207 + r] = net
                .e44_reflexes_control_right_hand_index_finger_distal_error_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[208 + r] = net
                .e44_reflexes_control_right_hand_index_finger_distal_error_acc[2 + r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_fast.state (ensemble, 1000 neurons)
    {
        net.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_in = [0.0; 1];
        for r in 0..1 {
            net.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_in[r]
                += net.lp2_x[6 + r];
        }
        for r in 0..1 {
            net.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_in[r]
                += net.lp2_x[7 + r];
        }
        unsafe {
            lif_step_encoded(
                &E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_LIF,
                E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_ENC,
                E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_BIAS,
                &net.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_in,
                E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_GAIN,
                &[net.lp3_x[202]],
                &mut net
                    .e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_v,
                &mut net
                    .e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_r,
                &mut net
                    .e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_p,
                &mut [],
                &mut net
                    .e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E45_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_FAST_STATE_COLS,
            &net.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_spk,
            &mut net.e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_acc,
        );
        for r in 0..1 {
            net.lp2_u[7 + r] = net
                .e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[203 + r] = net
                .e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].i_slow.state (ensemble, 1200 neurons)
    {
        net.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_in = [0.0; 1];
        for r in 0..1 {
            net.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_in[r]
                += net.lp6_x[2 + r];
        }
        for r in 0..1 {
            net.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_in[r]
                += net.lp6_x[3 + r];
        }
        unsafe {
            lif_step_encoded(
                &E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_LIF,
                E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_ENC,
                E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_BIAS,
                &net.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_in,
                E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_GAIN,
                &[net.lp3_x[205]],
                &mut net
                    .e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_v,
                &mut net
                    .e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_r,
                &mut net
                    .e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_p,
                &mut [],
                &mut net
                    .e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E46_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_I_SLOW_STATE_COLS,
            &net.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_spk,
            &mut net.e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_acc,
        );
        for r in 0..1 {
            net.lp6_u[3 + r] = net
                .e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[206 + r] = net
                .e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Distal].out (ensemble, 470 neurons)
    {
        net.e47_reflexes_control_right_hand_index_finger_distal_out_in = [0.0; 1];
        for r in 0..1 {
            net.e47_reflexes_control_right_hand_index_finger_distal_out_in[r]
                += net.lp3_x[208 + r];
        }
        for r in 0..1 {
            net.e47_reflexes_control_right_hand_index_finger_distal_out_in[r]
                += net.lp3_x[209 + r];
        }
        for r in 0..1 {
            net.e47_reflexes_control_right_hand_index_finger_distal_out_in[r]
                += net.lp3_x[210 + r];
        }
        unsafe {
            lif_step_encoded(
                &E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_LIF,
                E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_ENC,
                E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_BIAS,
                &net.e47_reflexes_control_right_hand_index_finger_distal_out_in,
                E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_GAIN,
                &[net.lp3_x[215]],
                &mut net.e47_reflexes_control_right_hand_index_finger_distal_out_v,
                &mut net.e47_reflexes_control_right_hand_index_finger_distal_out_r,
                &mut net.e47_reflexes_control_right_hand_index_finger_distal_out_p,
                &mut [],
                &mut net.e47_reflexes_control_right_hand_index_finger_distal_out_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E47_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_DISTAL_OUT_COLS,
            &net.e47_reflexes_control_right_hand_index_finger_distal_out_spk,
            &mut net.e47_reflexes_control_right_hand_index_finger_distal_out_acc,
        );
        for r in 0..1 {
            net.lp3_u[211 + r] = net
                .e47_reflexes_control_right_hand_index_finger_distal_out_acc[r];
        }
    }
    // reflexes.gate[Right_Hand_Index_Finger_Proximal].inhib (ensemble, 200 neurons)
    {
        net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_in = [0.0; 1];
        for r in 0..1 {
            net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_in[r]
                += net.lp3_x[219 + r];
        }
        unsafe {
            lif_step_encoded(
                &E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_LIF,
                E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_ENC,
                E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_BIAS,
                &net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_in,
                E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_GAIN,
                &[net.lp3_x[220]],
                &mut net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_v,
                &mut net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_r,
                &mut net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_p,
                &mut [],
                &mut net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E48_REFLEXES_GATE_RIGHT_HAND_INDEX_FINGER_PROXIMAL_INHIB_COLS,
            &net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_spk,
            &mut net.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_acc,
        );
        for r in 0..1 {
            net.lp3_u[221 + r] = net
                .e48_reflexes_gate_right_hand_index_finger_proximal_inhib_acc[r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].error (ensemble, 500 neurons)
    {
        net.e49_reflexes_control_right_hand_index_finger_proximal_error_in = [0.0; 1];
        for r in 0..1 {
            net.e49_reflexes_control_right_hand_index_finger_proximal_error_in[r]
                += net.lp3_x[224 + r];
        }
        for r in 0..1 {
            net.e49_reflexes_control_right_hand_index_finger_proximal_error_in[r]
                += net.lp3_x[225 + r];
        }
        unsafe {
            lif_step_encoded(
                &E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_LIF,
                E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_ENC,
                E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_BIAS,
                &net.e49_reflexes_control_right_hand_index_finger_proximal_error_in,
                E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_GAIN,
                &[net.lp3_x[236]],
                &mut net.e49_reflexes_control_right_hand_index_finger_proximal_error_v,
                &mut net.e49_reflexes_control_right_hand_index_finger_proximal_error_r,
                &mut net.e49_reflexes_control_right_hand_index_finger_proximal_error_p,
                &mut [],
                &mut net.e49_reflexes_control_right_hand_index_finger_proximal_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E49_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_ERROR_COLS,
            &net.e49_reflexes_control_right_hand_index_finger_proximal_error_spk,
            &mut net.e49_reflexes_control_right_hand_index_finger_proximal_error_acc,
        );
        for r in 0..1 {
            net.lp3_u[228 + r] = net
                .e49_reflexes_control_right_hand_index_finger_proximal_error_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[231 + r] = net
                .e49_reflexes_control_right_hand_index_finger_proximal_error_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[232 + r] = net
                .e49_reflexes_control_right_hand_index_finger_proximal_error_acc[2 + r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_fast.state (ensemble, 1000 neurons)
    {
        net.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_in = [0.0; 1];
        for r in 0..1 {
            net.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_in[r]
                += net.lp2_x[8 + r];
        }
        for r in 0..1 {
            net.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_in[r]
                += net.lp2_x[9 + r];
        }
        unsafe {
            lif_step_encoded(
                &E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_LIF,
                E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_ENC,
                E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_BIAS,
                &net
                    .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_in,
                E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_GAIN,
                &[net.lp3_x[226]],
                &mut net
                    .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_v,
                &mut net
                    .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_r,
                &mut net
                    .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_p,
                &mut [],
                &mut net
                    .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E50_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_FAST_STATE_COLS,
            &net.e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_spk,
            &mut net
                .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_acc,
        );
        for r in 0..1 {
            net.lp2_u[9 + r] = net
                .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[227 + r] = net
                .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].i_slow.state (ensemble, 1200 neurons)
    {
        net.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_in = [0.0; 1];
        for r in 0..1 {
            net.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_in[r]
                += net.lp6_x[4 + r];
        }
        for r in 0..1 {
            net.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_in[r]
                += net.lp6_x[5 + r];
        }
        unsafe {
            lif_step_encoded(
                &E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_LIF,
                E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_ENC,
                E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_BIAS,
                &net
                    .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_in,
                E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_GAIN,
                &[net.lp3_x[229]],
                &mut net
                    .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_v,
                &mut net
                    .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_r,
                &mut net
                    .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_p,
                &mut [],
                &mut net
                    .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E51_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_I_SLOW_STATE_COLS,
            &net.e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_spk,
            &mut net
                .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_acc,
        );
        for r in 0..1 {
            net.lp6_u[5 + r] = net
                .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[230 + r] = net
                .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Index_Finger_Proximal].out (ensemble, 470 neurons)
    {
        net.e52_reflexes_control_right_hand_index_finger_proximal_out_in = [0.0; 1];
        for r in 0..1 {
            net.e52_reflexes_control_right_hand_index_finger_proximal_out_in[r]
                += net.lp3_x[232 + r];
        }
        for r in 0..1 {
            net.e52_reflexes_control_right_hand_index_finger_proximal_out_in[r]
                += net.lp3_x[233 + r];
        }
        for r in 0..1 {
            net.e52_reflexes_control_right_hand_index_finger_proximal_out_in[r]
                += net.lp3_x[234 + r];
        }
        unsafe {
            lif_step_encoded(
                &E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_LIF,
                E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_ENC,
                E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_BIAS,
                &net.e52_reflexes_control_right_hand_index_finger_proximal_out_in,
                E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_GAIN,
                &[net.lp3_x[239]],
                &mut net.e52_reflexes_control_right_hand_index_finger_proximal_out_v,
                &mut net.e52_reflexes_control_right_hand_index_finger_proximal_out_r,
                &mut net.e52_reflexes_control_right_hand_index_finger_proximal_out_p,
                &mut [],
                &mut net.e52_reflexes_control_right_hand_index_finger_proximal_out_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E52_REFLEXES_CONTROL_RIGHT_HAND_INDEX_FINGER_PROXIMAL_OUT_COLS,
            &net.e52_reflexes_control_right_hand_index_finger_proximal_out_spk,
            &mut net.e52_reflexes_control_right_hand_index_finger_proximal_out_acc,
        );
        for r in 0..1 {
            net.lp3_u[235 + r] = net
                .e52_reflexes_control_right_hand_index_finger_proximal_out_acc[r];
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Proximal].inhib (ensemble, 200 neurons)
    {
        net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_in = [0.0; 1];
        for r in 0..1 {
            net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_in[r]
                += net.lp3_x[243 + r];
        }
        unsafe {
            lif_step_encoded(
                &E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_LIF,
                E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_ENC,
                E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_BIAS,
                &net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_in,
                E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_GAIN,
                &[net.lp3_x[244]],
                &mut net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_v,
                &mut net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_r,
                &mut net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_p,
                &mut [],
                &mut net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E53_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_INHIB_COLS,
            &net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_spk,
            &mut net.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_acc,
        );
        for r in 0..1 {
            net.lp3_u[245 + r] = net
                .e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_acc[r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].error (ensemble, 500 neurons)
    {
        net.e54_reflexes_control_right_hand_middle_finger_proximal_error_in = [0.0; 1];
        for r in 0..1 {
            net.e54_reflexes_control_right_hand_middle_finger_proximal_error_in[r]
                += net.lp3_x[248 + r];
        }
        for r in 0..1 {
            net.e54_reflexes_control_right_hand_middle_finger_proximal_error_in[r]
                += net.lp3_x[249 + r];
        }
        unsafe {
            lif_step_encoded(
                &E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_LIF,
                E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_ENC,
                E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_BIAS,
                &net.e54_reflexes_control_right_hand_middle_finger_proximal_error_in,
                E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_GAIN,
                &[net.lp3_x[260]],
                &mut net.e54_reflexes_control_right_hand_middle_finger_proximal_error_v,
                &mut net.e54_reflexes_control_right_hand_middle_finger_proximal_error_r,
                &mut net.e54_reflexes_control_right_hand_middle_finger_proximal_error_p,
                &mut [],
                &mut net.e54_reflexes_control_right_hand_middle_finger_proximal_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E54_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_ERROR_COLS,
            &net.e54_reflexes_control_right_hand_middle_finger_proximal_error_spk,
            &mut net.e54_reflexes_control_right_hand_middle_finger_proximal_error_acc,
        );
        for r in 0..1 {
            net.lp3_u[252 + r] = net
                .e54_reflexes_control_right_hand_middle_finger_proximal_error_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[255 + r] = net
                .e54_reflexes_control_right_hand_middle_finger_proximal_error_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[256 + r] = net
                .e54_reflexes_control_right_hand_middle_finger_proximal_error_acc[2 + r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_fast.state (ensemble, 1000 neurons)
    {
        net.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_in = [0.0; 1];
        for r in 0..1 {
            net.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_in[r]
                += net.lp2_x[10 + r];
        }
        for r in 0..1 {
            net.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_in[r]
                += net.lp2_x[11 + r];
        }
        unsafe {
            lif_step_encoded(
                &E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_LIF,
                E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_ENC,
                E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_BIAS,
                &net
                    .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_in,
                E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_GAIN,
                &[net.lp3_x[250]],
                &mut net
                    .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_v,
                &mut net
                    .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_r,
                &mut net
                    .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_p,
                &mut [],
                &mut net
                    .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E55_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_FAST_STATE_COLS,
            &net.e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_spk,
            &mut net
                .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_acc,
        );
        for r in 0..1 {
            net.lp2_u[11 + r] = net
                .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[251 + r] = net
                .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].i_slow.state (ensemble, 1200 neurons)
    {
        net.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_in = [0.0; 1];
        for r in 0..1 {
            net.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_in[r]
                += net.lp6_x[6 + r];
        }
        for r in 0..1 {
            net.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_in[r]
                += net.lp6_x[7 + r];
        }
        unsafe {
            lif_step_encoded(
                &E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_LIF,
                E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_ENC,
                E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_BIAS,
                &net
                    .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_in,
                E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_GAIN,
                &[net.lp3_x[253]],
                &mut net
                    .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_v,
                &mut net
                    .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_r,
                &mut net
                    .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_p,
                &mut [],
                &mut net
                    .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E56_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_I_SLOW_STATE_COLS,
            &net.e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_spk,
            &mut net
                .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_acc,
        );
        for r in 0..1 {
            net.lp6_u[7 + r] = net
                .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[254 + r] = net
                .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Proximal].out (ensemble, 470 neurons)
    {
        net.e57_reflexes_control_right_hand_middle_finger_proximal_out_in = [0.0; 1];
        for r in 0..1 {
            net.e57_reflexes_control_right_hand_middle_finger_proximal_out_in[r]
                += net.lp3_x[256 + r];
        }
        for r in 0..1 {
            net.e57_reflexes_control_right_hand_middle_finger_proximal_out_in[r]
                += net.lp3_x[257 + r];
        }
        for r in 0..1 {
            net.e57_reflexes_control_right_hand_middle_finger_proximal_out_in[r]
                += net.lp3_x[258 + r];
        }
        unsafe {
            lif_step_encoded(
                &E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_LIF,
                E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_ENC,
                E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_BIAS,
                &net.e57_reflexes_control_right_hand_middle_finger_proximal_out_in,
                E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_GAIN,
                &[net.lp3_x[263]],
                &mut net.e57_reflexes_control_right_hand_middle_finger_proximal_out_v,
                &mut net.e57_reflexes_control_right_hand_middle_finger_proximal_out_r,
                &mut net.e57_reflexes_control_right_hand_middle_finger_proximal_out_p,
                &mut [],
                &mut net.e57_reflexes_control_right_hand_middle_finger_proximal_out_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E57_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_PROXIMAL_OUT_COLS,
            &net.e57_reflexes_control_right_hand_middle_finger_proximal_out_spk,
            &mut net.e57_reflexes_control_right_hand_middle_finger_proximal_out_acc,
        );
        for r in 0..1 {
            net.lp3_u[259 + r] = net
                .e57_reflexes_control_right_hand_middle_finger_proximal_out_acc[r];
        }
    }
    // reflexes.gate[Right_Hand_Middle_Finger_Distal].inhib (ensemble, 200 neurons)
    {
        net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_in = [0.0; 1];
        for r in 0..1 {
            net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_in[r]
                += net.lp3_x[267 + r];
        }
        unsafe {
            lif_step_encoded(
                &E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_LIF,
                E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_ENC,
                E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_BIAS,
                &net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_in,
                E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_GAIN,
                &[net.lp3_x[268]],
                &mut net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_v,
                &mut net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_r,
                &mut net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_p,
                &mut [],
                &mut net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E58_REFLEXES_GATE_RIGHT_HAND_MIDDLE_FINGER_DISTAL_INHIB_COLS,
            &net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_spk,
            &mut net.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_acc,
        );
        for r in 0..1 {
            net.lp3_u[269 + r] = net
                .e58_reflexes_gate_right_hand_middle_finger_distal_inhib_acc[r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].error (ensemble, 500 neurons)
    {
        net.e59_reflexes_control_right_hand_middle_finger_distal_error_in = [0.0; 1];
        for r in 0..1 {
            net.e59_reflexes_control_right_hand_middle_finger_distal_error_in[r]
                += net.lp3_x[272 + r];
        }
        for r in 0..1 {
            net.e59_reflexes_control_right_hand_middle_finger_distal_error_in[r]
                += net.lp3_x[273 + r];
        }
        unsafe {
            lif_step_encoded(
                &E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_LIF,
                E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_ENC,
                E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_BIAS,
                &net.e59_reflexes_control_right_hand_middle_finger_distal_error_in,
                E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_GAIN,
                &[net.lp3_x[284]],
                &mut net.e59_reflexes_control_right_hand_middle_finger_distal_error_v,
                &mut net.e59_reflexes_control_right_hand_middle_finger_distal_error_r,
                &mut net.e59_reflexes_control_right_hand_middle_finger_distal_error_p,
                &mut [],
                &mut net.e59_reflexes_control_right_hand_middle_finger_distal_error_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E59_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_ERROR_COLS,
            &net.e59_reflexes_control_right_hand_middle_finger_distal_error_spk,
            &mut net.e59_reflexes_control_right_hand_middle_finger_distal_error_acc,
        );
        for r in 0..1 {
            net.lp3_u[276 + r] = net
                .e59_reflexes_control_right_hand_middle_finger_distal_error_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[279 + r] = net
                .e59_reflexes_control_right_hand_middle_finger_distal_error_acc[1 + r];
        }
        for r in 0..1 {
            net.lp3_u[280 + r] = net
                .e59_reflexes_control_right_hand_middle_finger_distal_error_acc[2 + r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_fast.state (ensemble, 1000 neurons)
    {
        net.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_in = [0.0; 1];
        for r in 0..1 {
            net.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_in[r]
                += net.lp2_x[12 + r];
        }
        for r in 0..1 {
            net.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_in[r]
                += net.lp2_x[13 + r];
        }
        unsafe {
            lif_step_encoded(
                &E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_LIF,
                E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_ENC,
                E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_BIAS,
                &net
                    .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_in,
                E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_GAIN,
                &[net.lp3_x[274]],
                &mut net
                    .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_v,
                &mut net
                    .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_r,
                &mut net
                    .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_p,
                &mut [],
                &mut net
                    .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E60_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_FAST_STATE_COLS,
            &net.e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_spk,
            &mut net
                .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_acc,
        );
        for r in 0..1 {
            net.lp2_u[13 + r] = net
                .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[275 + r] = net
                .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].i_slow.state (ensemble, 1200 neurons)
    {
        net.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_in = [0.0; 1];
        for r in 0..1 {
            net.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_in[r]
                += net.lp6_x[8 + r];
        }
        for r in 0..1 {
            net.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_in[r]
                += net.lp6_x[9 + r];
        }
        unsafe {
            lif_step_encoded(
                &E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_LIF,
                E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_ENC,
                E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_BIAS,
                &net
                    .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_in,
                E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_GAIN,
                &[net.lp3_x[277]],
                &mut net
                    .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_v,
                &mut net
                    .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_r,
                &mut net
                    .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_p,
                &mut [],
                &mut net
                    .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E61_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_I_SLOW_STATE_COLS,
            &net.e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_spk,
            &mut net
                .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_acc,
        );
        for r in 0..1 {
            net.lp6_u[9 + r] = net
                .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_acc[r];
        }
        for r in 0..1 {
            net.lp3_u[278 + r] = net
                .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_acc[1
                + r];
        }
    }
    // reflexes.control[Right_Hand_Middle_Finger_Distal].out (ensemble, 470 neurons)
    {
        net.e62_reflexes_control_right_hand_middle_finger_distal_out_in = [0.0; 1];
        for r in 0..1 {
            net.e62_reflexes_control_right_hand_middle_finger_distal_out_in[r]
                += net.lp3_x[280 + r];
        }
        for r in 0..1 {
            net.e62_reflexes_control_right_hand_middle_finger_distal_out_in[r]
                += net.lp3_x[281 + r];
        }
        for r in 0..1 {
            net.e62_reflexes_control_right_hand_middle_finger_distal_out_in[r]
                += net.lp3_x[282 + r];
        }
        unsafe {
            lif_step_encoded(
                &E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_LIF,
                E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_ENC,
                E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_BIAS,
                &net.e62_reflexes_control_right_hand_middle_finger_distal_out_in,
                E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_GAIN,
                &[net.lp3_x[287]],
                &mut net.e62_reflexes_control_right_hand_middle_finger_distal_out_v,
                &mut net.e62_reflexes_control_right_hand_middle_finger_distal_out_r,
                &mut net.e62_reflexes_control_right_hand_middle_finger_distal_out_p,
                &mut [],
                &mut net.e62_reflexes_control_right_hand_middle_finger_distal_out_spk,
            );
        }
        snnc_runtime::decode::spikes(
            E62_REFLEXES_CONTROL_RIGHT_HAND_MIDDLE_FINGER_DISTAL_OUT_COLS,
            &net.e62_reflexes_control_right_hand_middle_finger_distal_out_spk,
            &mut net.e62_reflexes_control_right_hand_middle_finger_distal_out_acc,
        );
        for r in 0..1 {
            net.lp3_u[283 + r] = net
                .e62_reflexes_control_right_hand_middle_finger_distal_out_acc[r];
        }
    }
    snnc_runtime::synapse::lowpass(
        0.9966722160545233f64,
        0.0033277839454766787f64,
        &mut net.lp6_x,
        &net.lp6_u,
    );
    snnc_runtime::synapse::lowpass(
        0.9672161004820059f64,
        0.0327838995179941f64,
        &mut net.lp5_x,
        &net.lp5_u,
    );
    snnc_runtime::synapse::lowpass(
        0.951229424500714f64,
        0.04877057549928599f64,
        &mut net.lp4_x,
        &net.lp4_u,
    );
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.lp3_x,
        &net.lp3_u,
    );
    snnc_runtime::synapse::lowpass(
        0.9801986733067553f64,
        0.0198013266932447f64,
        &mut net.lp2_x,
        &net.lp2_u,
    );
    snnc_runtime::synapse::lowpass(
        0.9048374180359595f64,
        0.09516258196404043f64,
        &mut net.lp1_x,
        &net.lp1_u,
    );
    snnc_runtime::synapse::lowpass(
        0.9900498337491681f64,
        0.009950166250831947f64,
        &mut net.lp0_x,
        &net.lp0_u,
    );
    let v: [F; 2] = core::array::from_fn(|r| net.lp3_x[109 + r]);
    net.c143_reflexes_contact_right_hand_thumb_flexion_motion_reflexes_contact_right_hand_thumb_flexion_motion_line
        .write(&v);
    let v: [F; 2] = core::array::from_fn(|r| net.lp3_x[122 + r]);
    net.c155_reflexes_contact_right_hand_index_finger_distal_motion_reflexes_contact_right_hand_index_finger_distal_motion_line
        .write(&v);
    let v: [F; 2] = core::array::from_fn(|r| net.lp3_x[135 + r]);
    net.c167_reflexes_contact_right_hand_index_finger_proximal_motion_reflexes_contact_right_hand_index_finger_proximal_motion_line
        .write(&v);
    let v: [F; 2] = core::array::from_fn(|r| net.lp3_x[148 + r]);
    net.c179_reflexes_contact_right_hand_middle_finger_proximal_motion_reflexes_contact_right_hand_middle_finger_proximal_motion_line
        .write(&v);
    let v: [F; 2] = core::array::from_fn(|r| net.lp3_x[161 + r]);
    net.c191_reflexes_contact_right_hand_middle_finger_distal_motion_reflexes_contact_right_hand_middle_finger_distal_motion_line
        .write(&v);
    // probe `contact[Right_Hand_Thumb_Flexion]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n56_reflexes_contact_right_hand_thumb_flexion_contact_out[r]
        });
        net.probe0_contact_right_hand_thumb_flexion = net.probe0_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe0_x,
            &raw,
        );
    }
    // probe `correction_y[Right_Hand_Thumb_Flexion]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n84_reflexes_control_right_hand_thumb_flexion_y_out[r]
        });
        net.probe1_correction_y_right_hand_thumb_flexion = net.probe1_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe1_x,
            &raw,
        );
    }
    // probe `contact[Right_Hand_Index_Finger_Distal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n61_reflexes_contact_right_hand_index_finger_distal_contact_out[r]
        });
        net.probe2_contact_right_hand_index_finger_distal = net.probe2_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe2_x,
            &raw,
        );
    }
    // probe `correction_y[Right_Hand_Index_Finger_Distal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n98_reflexes_control_right_hand_index_finger_distal_y_out[r]
        });
        net.probe3_correction_y_right_hand_index_finger_distal = net.probe3_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe3_x,
            &raw,
        );
    }
    // probe `contact[Right_Hand_Index_Finger_Proximal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n66_reflexes_contact_right_hand_index_finger_proximal_contact_out[r]
        });
        net.probe4_contact_right_hand_index_finger_proximal = net.probe4_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe4_x,
            &raw,
        );
    }
    // probe `correction_y[Right_Hand_Index_Finger_Proximal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n112_reflexes_control_right_hand_index_finger_proximal_y_out[r]
        });
        net.probe5_correction_y_right_hand_index_finger_proximal = net.probe5_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe5_x,
            &raw,
        );
    }
    // probe `contact[Right_Hand_Middle_Finger_Proximal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n71_reflexes_contact_right_hand_middle_finger_proximal_contact_out[r]
        });
        net.probe6_contact_right_hand_middle_finger_proximal = net.probe6_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe6_x,
            &raw,
        );
    }
    // probe `correction_y[Right_Hand_Middle_Finger_Proximal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n126_reflexes_control_right_hand_middle_finger_proximal_y_out[r]
        });
        net.probe7_correction_y_right_hand_middle_finger_proximal = net.probe7_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe7_x,
            &raw,
        );
    }
    // probe `contact[Right_Hand_Middle_Finger_Distal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n76_reflexes_contact_right_hand_middle_finger_distal_contact_out[r]
        });
        net.probe8_contact_right_hand_middle_finger_distal = net.probe8_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe8_x,
            &raw,
        );
    }
    // probe `correction_y[Right_Hand_Middle_Finger_Distal]`
    {
        let raw: [F; 1] = core::array::from_fn(|r| {
            net.n140_reflexes_control_right_hand_middle_finger_distal_y_out[r]
        });
        net.probe9_correction_y_right_hand_middle_finger_distal = net.probe9_x;
        snnc_runtime::synapse::lowpass(
            0.9048374180359595f64,
            0.09516258196404043f64,
            &mut net.probe9_x,
            &raw,
        );
    }
    // probe `activation`
    {
        let raw: [F; 4] = core::array::from_fn(|r| net.inputs.activate[r]);
        net.probe10_activation = raw;
    }
    // probe `commands`
    {
        let raw: [F; 9] = core::array::from_fn(|r| net.outputs.command[r]);
        net.probe11_commands = raw;
    }
}
impl snnc_runtime::Model for Network {
    const NAME: &'static str = NAME;
    const DT: f64 = DT;
    const NEURONS: usize = 25100;
    const INPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[
        snnc_runtime::Channel {
            input: "activate",
            size: 4,
            index: 0,
            label: Some("cylinder"),
        },
        snnc_runtime::Channel {
            input: "activate",
            size: 4,
            index: 1,
            label: Some("pinch"),
        },
        snnc_runtime::Channel {
            input: "activate",
            size: 4,
            index: 2,
            label: Some("sphere"),
        },
        snnc_runtime::Channel {
            input: "activate",
            size: 4,
            index: 3,
            label: Some("rest"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 0,
            label: Some("Right_Hand_Thumb_Flexion"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 1,
            label: Some("Right_Hand_Thumb_Opposition"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 2,
            label: Some("Right_Hand_Index_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 3,
            label: Some("Right_Hand_Index_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 4,
            label: Some("Right_Hand_Middle_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 5,
            label: Some("Right_Hand_Middle_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 6,
            label: Some("Right_Hand_Ring_Finger"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 7,
            label: Some("Right_Hand_Pinky"),
        },
        snnc_runtime::Channel {
            input: "position",
            size: 9,
            index: 8,
            label: Some("Right_Hand_Finger_Spread"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 0,
            label: Some("Right_Hand_Thumb_Flexion"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 1,
            label: Some("Right_Hand_Thumb_Opposition"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 2,
            label: Some("Right_Hand_Index_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 3,
            label: Some("Right_Hand_Index_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 4,
            label: Some("Right_Hand_Middle_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 5,
            label: Some("Right_Hand_Middle_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 6,
            label: Some("Right_Hand_Ring_Finger"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 7,
            label: Some("Right_Hand_Pinky"),
        },
        snnc_runtime::Channel {
            input: "effort",
            size: 9,
            index: 8,
            label: Some("Right_Hand_Finger_Spread"),
        },
    ];
    const OUTPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 0,
            label: Some("Right_Hand_Thumb_Flexion"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 1,
            label: Some("Right_Hand_Thumb_Opposition"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 2,
            label: Some("Right_Hand_Index_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 3,
            label: Some("Right_Hand_Index_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 4,
            label: Some("Right_Hand_Middle_Finger_Distal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 5,
            label: Some("Right_Hand_Middle_Finger_Proximal"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 6,
            label: Some("Right_Hand_Ring_Finger"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 7,
            label: Some("Right_Hand_Pinky"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 9,
            index: 8,
            label: Some("Right_Hand_Finger_Spread"),
        },
    ];
    const INPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "activate",
            size: 4,
            labels: &["cylinder", "pinch", "sphere", "rest"],
            meta: &[
                ("ros_topic", "/softgrasp/affordance"),
                ("ros_field", "data"),
                ("ros_type", "std_msgs/Float64MultiArray"),
                (
                    "description",
                    "activation signal per hand primitive; a rising edge starts one grasp",
                ),
            ],
        },
        snnc_runtime::Port {
            name: "position",
            size: 9,
            labels: &[
                "Right_Hand_Thumb_Flexion",
                "Right_Hand_Thumb_Opposition",
                "Right_Hand_Index_Finger_Distal",
                "Right_Hand_Index_Finger_Proximal",
                "Right_Hand_Middle_Finger_Distal",
                "Right_Hand_Middle_Finger_Proximal",
                "Right_Hand_Ring_Finger",
                "Right_Hand_Pinky",
                "Right_Hand_Finger_Spread",
            ],
            meta: &[
                ("ros_topic", "/joint_states"),
                ("ros_field", "position"),
                ("ros_type", "sensor_msgs/JointState"),
            ],
        },
        snnc_runtime::Port {
            name: "effort",
            size: 9,
            labels: &[
                "Right_Hand_Thumb_Flexion",
                "Right_Hand_Thumb_Opposition",
                "Right_Hand_Index_Finger_Distal",
                "Right_Hand_Index_Finger_Proximal",
                "Right_Hand_Middle_Finger_Distal",
                "Right_Hand_Middle_Finger_Proximal",
                "Right_Hand_Ring_Finger",
                "Right_Hand_Pinky",
                "Right_Hand_Finger_Spread",
            ],
            meta: &[
                ("ros_topic", "/joint_states"),
                ("ros_field", "effort"),
                ("ros_type", "sensor_msgs/JointState"),
            ],
        },
    ];
    const OUTPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "command",
            size: 9,
            labels: &[
                "Right_Hand_Thumb_Flexion",
                "Right_Hand_Thumb_Opposition",
                "Right_Hand_Index_Finger_Distal",
                "Right_Hand_Index_Finger_Proximal",
                "Right_Hand_Middle_Finger_Distal",
                "Right_Hand_Middle_Finger_Proximal",
                "Right_Hand_Ring_Finger",
                "Right_Hand_Pinky",
                "Right_Hand_Finger_Spread",
            ],
            meta: &[
                ("ros_topic", "/right_hand/joint_trajectory"),
                ("ros_field", "positions"),
                ("ros_type", "trajectory_msgs/JointTrajectory"),
            ],
        },
    ];
    const PARAMS: &'static [snnc_runtime::Param] = &[
        snnc_runtime::Param {
            path: "effort_target[Right_Hand_Thumb_Flexion]",
            default: 3.0f64,
            min: 0.0f64,
            max: 6.0f64,
        },
        snnc_runtime::Param {
            path: "effort_target[Right_Hand_Index_Finger_Distal]",
            default: 2.0f64,
            min: 0.0f64,
            max: 4.1f64,
        },
        snnc_runtime::Param {
            path: "effort_target[Right_Hand_Index_Finger_Proximal]",
            default: 2.5f64,
            min: 0.0f64,
            max: 5.5f64,
        },
        snnc_runtime::Param {
            path: "effort_target[Right_Hand_Middle_Finger_Proximal]",
            default: 2.5f64,
            min: 0.0f64,
            max: 5.5f64,
        },
        snnc_runtime::Param {
            path: "effort_target[Right_Hand_Middle_Finger_Distal]",
            default: 2.0f64,
            min: 0.0f64,
            max: 4.1f64,
        },
    ];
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
            c if c < 4 => {
                if let Some(x) = self.inputs.activate.get_mut(c - 0) {
                    *x = <F as snnc_runtime::Real>::from_f64(value);
                }
            }
            c if c < 13 => {
                if let Some(x) = self.inputs.position.get_mut(c - 4) {
                    *x = <F as snnc_runtime::Real>::from_f64(value);
                }
            }
            c if c < 22 => {
                if let Some(x) = self.inputs.effort.get_mut(c - 13) {
                    *x = <F as snnc_runtime::Real>::from_f64(value);
                }
            }
            _ => {}
        }
    }
    fn set_param(&mut self, i: usize, value: f64) {
        let Some(v) = Self::PARAMS.get(i).and_then(|p| p.clamp(value)) else { return };
        match i {
            0 => self.params.effort_target_right_hand_thumb_flexion = v,
            1 => self.params.effort_target_right_hand_index_finger_distal = v,
            2 => self.params.effort_target_right_hand_index_finger_proximal = v,
            3 => self.params.effort_target_right_hand_middle_finger_proximal = v,
            4 => self.params.effort_target_right_hand_middle_finger_distal = v,
            _ => {}
        }
    }
    fn advance(&mut self) {
        self.step();
    }
    fn spikes(&self) -> usize {
        let lists: [usize; 63] = [
            self.e0_primitives_hand_cylinder_osc_osc_spk.len(),
            self.e1_primitives_hand_cylinder_state_spk.len(),
            self.e2_primitives_hand_pinch_osc_osc_spk.len(),
            self.e3_primitives_hand_pinch_state_spk.len(),
            self.e4_primitives_hand_sphere_osc_osc_spk.len(),
            self.e5_primitives_hand_sphere_state_spk.len(),
            self.e6_primitives_hand_rest_osc_osc_spk.len(),
            self.e7_primitives_hand_rest_state_spk.len(),
            self.e8_primitives_finger_thumb_error_spk.len(),
            self.e9_primitives_finger_thumb_act_spk.len(),
            self.e10_primitives_finger_thumb_opposition_error_spk.len(),
            self.e11_primitives_finger_thumb_opposition_act_spk.len(),
            self.e12_primitives_finger_index_error_spk.len(),
            self.e13_primitives_finger_index_act_spk.len(),
            self.e14_primitives_finger_middle_error_spk.len(),
            self.e15_primitives_finger_middle_act_spk.len(),
            self.e16_primitives_finger_ring_error_spk.len(),
            self.e17_primitives_finger_ring_act_spk.len(),
            self.e18_primitives_finger_pinky_error_spk.len(),
            self.e19_primitives_finger_pinky_act_spk.len(),
            self.e20_primitives_finger_finger_spread_error_spk.len(),
            self.e21_primitives_finger_finger_spread_act_spk.len(),
            self.e22_reflexes_opening_spk.len(),
            self.e23_reflexes_contact_right_hand_thumb_flexion_motion_spk.len(),
            self.e24_reflexes_contact_right_hand_thumb_flexion_inter_spk.len(),
            self.e25_reflexes_contact_right_hand_thumb_flexion_speed_spk.len(),
            self.e26_reflexes_contact_right_hand_index_finger_distal_motion_spk.len(),
            self.e27_reflexes_contact_right_hand_index_finger_distal_inter_spk.len(),
            self.e28_reflexes_contact_right_hand_index_finger_distal_speed_spk.len(),
            self.e29_reflexes_contact_right_hand_index_finger_proximal_motion_spk.len(),
            self.e30_reflexes_contact_right_hand_index_finger_proximal_inter_spk.len(),
            self.e31_reflexes_contact_right_hand_index_finger_proximal_speed_spk.len(),
            self.e32_reflexes_contact_right_hand_middle_finger_proximal_motion_spk.len(),
            self.e33_reflexes_contact_right_hand_middle_finger_proximal_inter_spk.len(),
            self.e34_reflexes_contact_right_hand_middle_finger_proximal_speed_spk.len(),
            self.e35_reflexes_contact_right_hand_middle_finger_distal_motion_spk.len(),
            self.e36_reflexes_contact_right_hand_middle_finger_distal_inter_spk.len(),
            self.e37_reflexes_contact_right_hand_middle_finger_distal_speed_spk.len(),
            self.e38_reflexes_gate_right_hand_thumb_flexion_inhib_spk.len(),
            self.e39_reflexes_control_right_hand_thumb_flexion_error_spk.len(),
            self.e40_reflexes_control_right_hand_thumb_flexion_i_fast_state_spk.len(),
            self.e41_reflexes_control_right_hand_thumb_flexion_i_slow_state_spk.len(),
            self.e42_reflexes_control_right_hand_thumb_flexion_out_spk.len(),
            self.e43_reflexes_gate_right_hand_index_finger_distal_inhib_spk.len(),
            self.e44_reflexes_control_right_hand_index_finger_distal_error_spk.len(),
            self
                .e45_reflexes_control_right_hand_index_finger_distal_i_fast_state_spk
                .len(),
            self
                .e46_reflexes_control_right_hand_index_finger_distal_i_slow_state_spk
                .len(),
            self.e47_reflexes_control_right_hand_index_finger_distal_out_spk.len(),
            self.e48_reflexes_gate_right_hand_index_finger_proximal_inhib_spk.len(),
            self.e49_reflexes_control_right_hand_index_finger_proximal_error_spk.len(),
            self
                .e50_reflexes_control_right_hand_index_finger_proximal_i_fast_state_spk
                .len(),
            self
                .e51_reflexes_control_right_hand_index_finger_proximal_i_slow_state_spk
                .len(),
            self.e52_reflexes_control_right_hand_index_finger_proximal_out_spk.len(),
            self.e53_reflexes_gate_right_hand_middle_finger_proximal_inhib_spk.len(),
            self.e54_reflexes_control_right_hand_middle_finger_proximal_error_spk.len(),
            self
                .e55_reflexes_control_right_hand_middle_finger_proximal_i_fast_state_spk
                .len(),
            self
                .e56_reflexes_control_right_hand_middle_finger_proximal_i_slow_state_spk
                .len(),
            self.e57_reflexes_control_right_hand_middle_finger_proximal_out_spk.len(),
            self.e58_reflexes_gate_right_hand_middle_finger_distal_inhib_spk.len(),
            self.e59_reflexes_control_right_hand_middle_finger_distal_error_spk.len(),
            self
                .e60_reflexes_control_right_hand_middle_finger_distal_i_fast_state_spk
                .len(),
            self
                .e61_reflexes_control_right_hand_middle_finger_distal_i_slow_state_spk
                .len(),
            self.e62_reflexes_control_right_hand_middle_finger_distal_out_spk.len(),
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
