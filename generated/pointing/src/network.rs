/// The precision this network was compiled for.
pub type F = f64;
/// Step in seconds.
pub const DT: f64 = 0.001f64;
/// The model's name.
pub const NAME: &str = "pointing";
/// Probe CSV columns after `t`, in the order of [`Network::probe_values`].
pub const PROBE_COLUMNS: [&str; 403] = [
    "grid_spikes[0]",
    "grid_spikes[1]",
    "grid_spikes[2]",
    "grid_spikes[3]",
    "grid_spikes[4]",
    "grid_spikes[5]",
    "grid_spikes[6]",
    "grid_spikes[7]",
    "grid_spikes[8]",
    "grid_spikes[9]",
    "grid_spikes[10]",
    "grid_spikes[11]",
    "grid_spikes[12]",
    "grid_spikes[13]",
    "grid_spikes[14]",
    "grid_spikes[15]",
    "grid_spikes[16]",
    "grid_spikes[17]",
    "grid_spikes[18]",
    "grid_spikes[19]",
    "grid_spikes[20]",
    "grid_spikes[21]",
    "grid_spikes[22]",
    "grid_spikes[23]",
    "grid_spikes[24]",
    "grid_spikes[25]",
    "grid_spikes[26]",
    "grid_spikes[27]",
    "grid_spikes[28]",
    "grid_spikes[29]",
    "grid_spikes[30]",
    "grid_spikes[31]",
    "grid_spikes[32]",
    "grid_spikes[33]",
    "grid_spikes[34]",
    "grid_spikes[35]",
    "grid_spikes[36]",
    "grid_spikes[37]",
    "grid_spikes[38]",
    "grid_spikes[39]",
    "grid_spikes[40]",
    "grid_spikes[41]",
    "grid_spikes[42]",
    "grid_spikes[43]",
    "grid_spikes[44]",
    "grid_spikes[45]",
    "grid_spikes[46]",
    "grid_spikes[47]",
    "grid_spikes[48]",
    "grid_spikes[49]",
    "grid_spikes[50]",
    "grid_spikes[51]",
    "grid_spikes[52]",
    "grid_spikes[53]",
    "grid_spikes[54]",
    "grid_spikes[55]",
    "grid_spikes[56]",
    "grid_spikes[57]",
    "grid_spikes[58]",
    "grid_spikes[59]",
    "grid_spikes[60]",
    "grid_spikes[61]",
    "grid_spikes[62]",
    "grid_spikes[63]",
    "grid_spikes[64]",
    "grid_spikes[65]",
    "grid_spikes[66]",
    "grid_spikes[67]",
    "grid_spikes[68]",
    "grid_spikes[69]",
    "grid_spikes[70]",
    "grid_spikes[71]",
    "grid_spikes[72]",
    "grid_spikes[73]",
    "grid_spikes[74]",
    "grid_spikes[75]",
    "grid_spikes[76]",
    "grid_spikes[77]",
    "grid_spikes[78]",
    "grid_spikes[79]",
    "grid_spikes[80]",
    "grid_spikes[81]",
    "grid_spikes[82]",
    "grid_spikes[83]",
    "grid_spikes[84]",
    "grid_spikes[85]",
    "grid_spikes[86]",
    "grid_spikes[87]",
    "grid_spikes[88]",
    "grid_spikes[89]",
    "grid_spikes[90]",
    "grid_spikes[91]",
    "grid_spikes[92]",
    "grid_spikes[93]",
    "grid_spikes[94]",
    "grid_spikes[95]",
    "grid_spikes[96]",
    "grid_spikes[97]",
    "grid_spikes[98]",
    "grid_spikes[99]",
    "grid_spikes[100]",
    "grid_spikes[101]",
    "grid_spikes[102]",
    "grid_spikes[103]",
    "grid_spikes[104]",
    "grid_spikes[105]",
    "grid_spikes[106]",
    "grid_spikes[107]",
    "grid_spikes[108]",
    "grid_spikes[109]",
    "grid_spikes[110]",
    "grid_spikes[111]",
    "grid_spikes[112]",
    "grid_spikes[113]",
    "grid_spikes[114]",
    "grid_spikes[115]",
    "grid_spikes[116]",
    "grid_spikes[117]",
    "grid_spikes[118]",
    "grid_spikes[119]",
    "grid_spikes[120]",
    "grid_spikes[121]",
    "grid_spikes[122]",
    "grid_spikes[123]",
    "grid_spikes[124]",
    "grid_spikes[125]",
    "grid_spikes[126]",
    "grid_spikes[127]",
    "grid_spikes[128]",
    "grid_spikes[129]",
    "grid_spikes[130]",
    "grid_spikes[131]",
    "grid_spikes[132]",
    "grid_spikes[133]",
    "grid_spikes[134]",
    "grid_spikes[135]",
    "grid_spikes[136]",
    "grid_spikes[137]",
    "grid_spikes[138]",
    "grid_spikes[139]",
    "grid_spikes[140]",
    "grid_spikes[141]",
    "grid_spikes[142]",
    "grid_spikes[143]",
    "grid_spikes[144]",
    "grid_spikes[145]",
    "grid_spikes[146]",
    "grid_spikes[147]",
    "grid_spikes[148]",
    "grid_spikes[149]",
    "grid_spikes[150]",
    "grid_spikes[151]",
    "grid_spikes[152]",
    "grid_spikes[153]",
    "grid_spikes[154]",
    "grid_spikes[155]",
    "grid_spikes[156]",
    "grid_spikes[157]",
    "grid_spikes[158]",
    "grid_spikes[159]",
    "grid_spikes[160]",
    "grid_spikes[161]",
    "grid_spikes[162]",
    "grid_spikes[163]",
    "grid_spikes[164]",
    "grid_spikes[165]",
    "grid_spikes[166]",
    "grid_spikes[167]",
    "grid_spikes[168]",
    "grid_spikes[169]",
    "grid_spikes[170]",
    "grid_spikes[171]",
    "grid_spikes[172]",
    "grid_spikes[173]",
    "grid_spikes[174]",
    "grid_spikes[175]",
    "grid_spikes[176]",
    "grid_spikes[177]",
    "grid_spikes[178]",
    "grid_spikes[179]",
    "grid_spikes[180]",
    "grid_spikes[181]",
    "grid_spikes[182]",
    "grid_spikes[183]",
    "grid_spikes[184]",
    "grid_spikes[185]",
    "grid_spikes[186]",
    "grid_spikes[187]",
    "grid_spikes[188]",
    "grid_spikes[189]",
    "grid_spikes[190]",
    "grid_spikes[191]",
    "grid_spikes[192]",
    "grid_spikes[193]",
    "grid_spikes[194]",
    "grid_spikes[195]",
    "grid_spikes[196]",
    "grid_spikes[197]",
    "grid_spikes[198]",
    "grid_spikes[199]",
    "grid_spikes[200]",
    "grid_spikes[201]",
    "grid_spikes[202]",
    "grid_spikes[203]",
    "grid_spikes[204]",
    "grid_spikes[205]",
    "grid_spikes[206]",
    "grid_spikes[207]",
    "grid_spikes[208]",
    "grid_spikes[209]",
    "grid_spikes[210]",
    "grid_spikes[211]",
    "grid_spikes[212]",
    "grid_spikes[213]",
    "grid_spikes[214]",
    "grid_spikes[215]",
    "grid_spikes[216]",
    "grid_spikes[217]",
    "grid_spikes[218]",
    "grid_spikes[219]",
    "grid_spikes[220]",
    "grid_spikes[221]",
    "grid_spikes[222]",
    "grid_spikes[223]",
    "grid_spikes[224]",
    "grid_spikes[225]",
    "grid_spikes[226]",
    "grid_spikes[227]",
    "grid_spikes[228]",
    "grid_spikes[229]",
    "grid_spikes[230]",
    "grid_spikes[231]",
    "grid_spikes[232]",
    "grid_spikes[233]",
    "grid_spikes[234]",
    "grid_spikes[235]",
    "grid_spikes[236]",
    "grid_spikes[237]",
    "grid_spikes[238]",
    "grid_spikes[239]",
    "grid_spikes[240]",
    "grid_spikes[241]",
    "grid_spikes[242]",
    "grid_spikes[243]",
    "grid_spikes[244]",
    "grid_spikes[245]",
    "grid_spikes[246]",
    "grid_spikes[247]",
    "grid_spikes[248]",
    "grid_spikes[249]",
    "grid_spikes[250]",
    "grid_spikes[251]",
    "grid_spikes[252]",
    "grid_spikes[253]",
    "grid_spikes[254]",
    "grid_spikes[255]",
    "grid_spikes[256]",
    "grid_spikes[257]",
    "grid_spikes[258]",
    "grid_spikes[259]",
    "grid_spikes[260]",
    "grid_spikes[261]",
    "grid_spikes[262]",
    "grid_spikes[263]",
    "grid_spikes[264]",
    "grid_spikes[265]",
    "grid_spikes[266]",
    "grid_spikes[267]",
    "grid_spikes[268]",
    "grid_spikes[269]",
    "grid_spikes[270]",
    "grid_spikes[271]",
    "grid_spikes[272]",
    "grid_spikes[273]",
    "grid_spikes[274]",
    "grid_spikes[275]",
    "grid_spikes[276]",
    "grid_spikes[277]",
    "grid_spikes[278]",
    "grid_spikes[279]",
    "grid_spikes[280]",
    "grid_spikes[281]",
    "grid_spikes[282]",
    "grid_spikes[283]",
    "grid_spikes[284]",
    "grid_spikes[285]",
    "grid_spikes[286]",
    "grid_spikes[287]",
    "grid_spikes[288]",
    "grid_spikes[289]",
    "grid_spikes[290]",
    "grid_spikes[291]",
    "grid_spikes[292]",
    "grid_spikes[293]",
    "grid_spikes[294]",
    "grid_spikes[295]",
    "grid_spikes[296]",
    "grid_spikes[297]",
    "grid_spikes[298]",
    "grid_spikes[299]",
    "grid_spikes[300]",
    "grid_spikes[301]",
    "grid_spikes[302]",
    "grid_spikes[303]",
    "grid_spikes[304]",
    "grid_spikes[305]",
    "grid_spikes[306]",
    "grid_spikes[307]",
    "grid_spikes[308]",
    "grid_spikes[309]",
    "grid_spikes[310]",
    "grid_spikes[311]",
    "grid_spikes[312]",
    "grid_spikes[313]",
    "grid_spikes[314]",
    "grid_spikes[315]",
    "grid_spikes[316]",
    "grid_spikes[317]",
    "grid_spikes[318]",
    "grid_spikes[319]",
    "grid_spikes[320]",
    "grid_spikes[321]",
    "grid_spikes[322]",
    "grid_spikes[323]",
    "grid_spikes[324]",
    "grid_spikes[325]",
    "grid_spikes[326]",
    "grid_spikes[327]",
    "grid_spikes[328]",
    "grid_spikes[329]",
    "grid_spikes[330]",
    "grid_spikes[331]",
    "grid_spikes[332]",
    "grid_spikes[333]",
    "grid_spikes[334]",
    "grid_spikes[335]",
    "grid_spikes[336]",
    "grid_spikes[337]",
    "grid_spikes[338]",
    "grid_spikes[339]",
    "grid_spikes[340]",
    "grid_spikes[341]",
    "grid_spikes[342]",
    "grid_spikes[343]",
    "grid_spikes[344]",
    "grid_spikes[345]",
    "grid_spikes[346]",
    "grid_spikes[347]",
    "grid_spikes[348]",
    "grid_spikes[349]",
    "grid_spikes[350]",
    "grid_spikes[351]",
    "grid_spikes[352]",
    "grid_spikes[353]",
    "grid_spikes[354]",
    "grid_spikes[355]",
    "grid_spikes[356]",
    "grid_spikes[357]",
    "grid_spikes[358]",
    "grid_spikes[359]",
    "grid_spikes[360]",
    "grid_spikes[361]",
    "grid_spikes[362]",
    "grid_spikes[363]",
    "grid_spikes[364]",
    "grid_spikes[365]",
    "grid_spikes[366]",
    "grid_spikes[367]",
    "grid_spikes[368]",
    "grid_spikes[369]",
    "grid_spikes[370]",
    "grid_spikes[371]",
    "grid_spikes[372]",
    "grid_spikes[373]",
    "grid_spikes[374]",
    "grid_spikes[375]",
    "grid_spikes[376]",
    "grid_spikes[377]",
    "grid_spikes[378]",
    "grid_spikes[379]",
    "grid_spikes[380]",
    "grid_spikes[381]",
    "grid_spikes[382]",
    "grid_spikes[383]",
    "grid_spikes[384]",
    "grid_spikes[385]",
    "grid_spikes[386]",
    "grid_spikes[387]",
    "grid_spikes[388]",
    "grid_spikes[389]",
    "grid_spikes[390]",
    "grid_spikes[391]",
    "grid_spikes[392]",
    "grid_spikes[393]",
    "grid_spikes[394]",
    "grid_spikes[395]",
    "grid_spikes[396]",
    "grid_spikes[397]",
    "grid_spikes[398]",
    "grid_spikes[399]",
    "commands[0]",
    "commands[1]",
    "commands[2]",
];
#[cfg(target_endian = "big")]
compile_error!("the constant pool is little-endian");
static BLOB: snnc_runtime::blob::Aligned<[u8; 359872]> = snnc_runtime::blob::Aligned(
    *include_bytes!("constants.bin"),
);
/// Fused outgoing columns of `motor_primitives.primitive[base].motor[right_arm_shoulder_pitch]` (spike height folded in).
static P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(0) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[base].motor[right_arm_shoulder_roll]` (spike height folded in).
static P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(64) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[base].motor[right_arm_elbow]` (spike height folded in).
static P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(128) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[up].motor[right_arm_shoulder_pitch]` (spike height folded in).
static P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(192) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[up].motor[right_arm_shoulder_roll]` (spike height folded in).
static P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(256) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[up].motor[right_arm_elbow]` (spike height folded in).
static P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(320) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[down].motor[right_arm_shoulder_pitch]` (spike height folded in).
static P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(384) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[down].motor[right_arm_shoulder_roll]` (spike height folded in).
static P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(448) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[down].motor[right_arm_elbow]` (spike height folded in).
static P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(512) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[left].motor[right_arm_shoulder_pitch]` (spike height folded in).
static P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(576) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[left].motor[right_arm_shoulder_roll]` (spike height folded in).
static P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(640) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[left].motor[right_arm_elbow]` (spike height folded in).
static P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(704) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[right].motor[right_arm_shoulder_pitch]` (spike height folded in).
static P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(768) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[right].motor[right_arm_shoulder_roll]` (spike height folded in).
static P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(832) as *const [[F; 1]; 2])
};
/// Fused outgoing columns of `motor_primitives.primitive[right].motor[right_arm_elbow]` (spike height folded in).
static P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_COLS: &[[F; 1]; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(896) as *const [[F; 1]; 2])
};
/// Weights of `target -> motor_primitives.primitive[up].motor[right_arm_shoulder_pitch]` (by pre column).
static C1_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(960) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[up].motor[right_arm_shoulder_roll]` (by pre column).
static C2_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1024) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[up].motor[right_arm_elbow]` (by pre column).
static C3_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1088) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[down].motor[right_arm_shoulder_pitch]` (by pre column).
static C4_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1152) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[down].motor[right_arm_shoulder_roll]` (by pre column).
static C5_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1216) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[down].motor[right_arm_elbow]` (by pre column).
static C6_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1280) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[left].motor[right_arm_shoulder_pitch]` (by pre column).
static C7_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1344) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[left].motor[right_arm_shoulder_roll]` (by pre column).
static C8_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1408) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[left].motor[right_arm_elbow]` (by pre column).
static C9_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1472) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[right].motor[right_arm_shoulder_pitch]` (by pre column).
static C10_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1536) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[right].motor[right_arm_shoulder_roll]` (by pre column).
static C11_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1600) as *const [[F; 1]; 1])
};
/// Weights of `target -> motor_primitives.primitive[right].motor[right_arm_elbow]` (by pre column).
static C12_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(1664) as *const [[F; 1]; 1])
};
/// Bias currents of `motor_primitives.primitive[base].motor[right_arm_shoulder_pitch]`.
static P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(1728) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[base].motor[right_arm_shoulder_pitch]`.
static P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(1792) as *const [F; 2])
};
const P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[up].motor[right_arm_shoulder_pitch]`.
static P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(1856) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[up].motor[right_arm_shoulder_pitch]`.
static P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(1920) as *const [F; 2])
};
const P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[down].motor[right_arm_shoulder_pitch]`.
static P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(1984) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[down].motor[right_arm_shoulder_pitch]`.
static P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2048) as *const [F; 2])
};
const P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[left].motor[right_arm_shoulder_pitch]`.
static P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2112) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[left].motor[right_arm_shoulder_pitch]`.
static P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2176) as *const [F; 2])
};
const P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[right].motor[right_arm_shoulder_pitch]`.
static P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2240) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[right].motor[right_arm_shoulder_pitch]`.
static P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2304) as *const [F; 2])
};
const P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Weights of `displacement[right_arm_shoulder_pitch] -> command[0]` (by pre column).
static C18_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(2368) as *const [[F; 1]; 1])
};
/// Weights of `start_pose[right_arm_shoulder_pitch] -> command[0]` (by pre column).
static C19_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(2432) as *const [[F; 1]; 1])
};
/// Bias currents of `motor_primitives.primitive[base].motor[right_arm_shoulder_roll]`.
static P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2496) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[base].motor[right_arm_shoulder_roll]`.
static P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2560) as *const [F; 2])
};
const P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[up].motor[right_arm_shoulder_roll]`.
static P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2624) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[up].motor[right_arm_shoulder_roll]`.
static P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2688) as *const [F; 2])
};
const P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[down].motor[right_arm_shoulder_roll]`.
static P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2752) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[down].motor[right_arm_shoulder_roll]`.
static P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2816) as *const [F; 2])
};
const P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[left].motor[right_arm_shoulder_roll]`.
static P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2880) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[left].motor[right_arm_shoulder_roll]`.
static P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(2944) as *const [F; 2])
};
const P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[right].motor[right_arm_shoulder_roll]`.
static P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3008) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[right].motor[right_arm_shoulder_roll]`.
static P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3072) as *const [F; 2])
};
const P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Weights of `displacement[right_arm_shoulder_roll] -> command[1]` (by pre column).
static C25_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(3136) as *const [[F; 1]; 1])
};
/// Weights of `start_pose[right_arm_shoulder_roll] -> command[1]` (by pre column).
static C26_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(3200) as *const [[F; 1]; 1])
};
/// Bias currents of `motor_primitives.primitive[base].motor[right_arm_elbow]`.
static P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3264) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[base].motor[right_arm_elbow]`.
static P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3328) as *const [F; 2])
};
const P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[up].motor[right_arm_elbow]`.
static P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3392) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[up].motor[right_arm_elbow]`.
static P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3456) as *const [F; 2])
};
const P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[down].motor[right_arm_elbow]`.
static P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3520) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[down].motor[right_arm_elbow]`.
static P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3584) as *const [F; 2])
};
const P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[left].motor[right_arm_elbow]`.
static P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3648) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[left].motor[right_arm_elbow]`.
static P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3712) as *const [F; 2])
};
const P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Bias currents of `motor_primitives.primitive[right].motor[right_arm_elbow]`.
static P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_BIAS: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3776) as *const [F; 2])
};
/// Initial voltages of `motor_primitives.primitive[right].motor[right_arm_elbow]`.
static P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_V0: &[F; 2] = unsafe {
    &*(BLOB.0.as_ptr().add(3840) as *const [F; 2])
};
const P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_LIF: snnc_runtime::lif::Lif<
    F,
> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Weights of `displacement[right_arm_elbow] -> command[2]` (by pre column).
static C32_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(3904) as *const [[F; 1]; 1])
};
/// Weights of `start_pose[right_arm_elbow] -> command[2]` (by pre column).
static C33_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(3968) as *const [[F; 1]; 1])
};
/// Weights of `motion_generation.go_cue -> motion_generation.grid[215]` (by pre column).
static C0_COLS: &[[F; 1]; 1] = unsafe {
    &*(BLOB.0.as_ptr().add(4032) as *const [[F; 1]; 1])
};
/// Bias currents of `motion_generation.grid`.
static P0_MOTION_GENERATION_GRID_BIAS: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(4096) as *const [F; 400])
};
/// Initial voltages of `motion_generation.grid`.
static P0_MOTION_GENERATION_GRID_V0: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(7296) as *const [F; 400])
};
const P0_MOTION_GENERATION_GRID_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Synapses of `motion_generation.grid_exc` by pre neuron (CSR offsets).
static G0_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(10496) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G0_POST: &[u32; 2320] = unsafe {
    &*(BLOB.0.as_ptr().add(12160) as *const [u32; 2320])
};
/// Weight of each synapse.
static G0_WEIGHT: &[F; 2320] = unsafe {
    &*(BLOB.0.as_ptr().add(21440) as *const [F; 2320])
};
/// Extra delay (steps) of each synapse.
static G0_DELAY: &[u32; 2320] = unsafe {
    &*(BLOB.0.as_ptr().add(40000) as *const [u32; 2320])
};
/// Synapses of `motion_generation.grid_inh` by pre neuron (CSR offsets).
static G1_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(49280) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G1_POST: &[u32; 4404] = unsafe {
    &*(BLOB.0.as_ptr().add(50944) as *const [u32; 4404])
};
/// Weight of each synapse.
static G1_WEIGHT: &[F; 4404] = unsafe {
    &*(BLOB.0.as_ptr().add(68608) as *const [F; 4404])
};
/// Extra delay (steps) of each synapse.
static G1_DELAY: &[u32; 4404] = unsafe {
    &*(BLOB.0.as_ptr().add(103872) as *const [u32; 4404])
};
/// Synapses of `motion_generation.to_inh` by pre neuron (CSR offsets).
static G2_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(121536) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G2_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(123200) as *const [u32; 800])
};
/// Weight of each synapse.
static G2_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(126400) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G2_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(132800) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[base].drive[right_arm_shoulder_pitch]` by pre neuron (CSR offsets).
static G4_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(136000) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G4_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(137664) as *const [u32; 800])
};
/// Weight of each synapse.
static G4_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(140864) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G4_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(147264) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[base].drive[right_arm_shoulder_roll]` by pre neuron (CSR offsets).
static G5_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(150464) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G5_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(152128) as *const [u32; 800])
};
/// Weight of each synapse.
static G5_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(155328) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G5_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(161728) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[base].drive[right_arm_elbow]` by pre neuron (CSR offsets).
static G6_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(164928) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G6_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(166592) as *const [u32; 800])
};
/// Weight of each synapse.
static G6_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(169792) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G6_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(176192) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[up].drive[right_arm_shoulder_pitch]` by pre neuron (CSR offsets).
static G7_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(179392) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G7_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(181056) as *const [u32; 800])
};
/// Weight of each synapse.
static G7_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(184256) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G7_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(190656) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[up].drive[right_arm_shoulder_roll]` by pre neuron (CSR offsets).
static G8_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(193856) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G8_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(195520) as *const [u32; 800])
};
/// Weight of each synapse.
static G8_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(198720) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G8_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(205120) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[up].drive[right_arm_elbow]` by pre neuron (CSR offsets).
static G9_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(208320) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G9_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(209984) as *const [u32; 800])
};
/// Weight of each synapse.
static G9_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(213184) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G9_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(219584) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[down].drive[right_arm_shoulder_pitch]` by pre neuron (CSR offsets).
static G10_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(222784) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G10_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(224448) as *const [u32; 800])
};
/// Weight of each synapse.
static G10_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(227648) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G10_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(234048) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[down].drive[right_arm_shoulder_roll]` by pre neuron (CSR offsets).
static G11_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(237248) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G11_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(238912) as *const [u32; 800])
};
/// Weight of each synapse.
static G11_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(242112) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G11_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(248512) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[down].drive[right_arm_elbow]` by pre neuron (CSR offsets).
static G12_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(251712) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G12_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(253376) as *const [u32; 800])
};
/// Weight of each synapse.
static G12_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(256576) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G12_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(262976) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[left].drive[right_arm_shoulder_pitch]` by pre neuron (CSR offsets).
static G13_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(266176) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G13_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(267840) as *const [u32; 800])
};
/// Weight of each synapse.
static G13_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(271040) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G13_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(277440) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[left].drive[right_arm_shoulder_roll]` by pre neuron (CSR offsets).
static G14_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(280640) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G14_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(282304) as *const [u32; 800])
};
/// Weight of each synapse.
static G14_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(285504) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G14_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(291904) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[left].drive[right_arm_elbow]` by pre neuron (CSR offsets).
static G15_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(295104) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G15_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(296768) as *const [u32; 800])
};
/// Weight of each synapse.
static G15_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(299968) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G15_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(306368) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[right].drive[right_arm_shoulder_pitch]` by pre neuron (CSR offsets).
static G16_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(309568) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G16_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(311232) as *const [u32; 800])
};
/// Weight of each synapse.
static G16_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(314432) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G16_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(320832) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[right].drive[right_arm_shoulder_roll]` by pre neuron (CSR offsets).
static G17_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(324032) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G17_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(325696) as *const [u32; 800])
};
/// Weight of each synapse.
static G17_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(328896) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G17_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(335296) as *const [u32; 800])
};
/// Synapses of `motor_primitives.primitive[right].drive[right_arm_elbow]` by pre neuron (CSR offsets).
static G18_OFFSETS: &[u32; 401] = unsafe {
    &*(BLOB.0.as_ptr().add(338496) as *const [u32; 401])
};
/// Post neuron of each synapse.
static G18_POST: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(340160) as *const [u32; 800])
};
/// Weight of each synapse.
static G18_WEIGHT: &[F; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(343360) as *const [F; 800])
};
/// Extra delay (steps) of each synapse.
static G18_DELAY: &[u32; 800] = unsafe {
    &*(BLOB.0.as_ptr().add(349760) as *const [u32; 800])
};
/// Bias currents of `motion_generation.inh`.
static P1_MOTION_GENERATION_INH_BIAS: &[F; 20] = unsafe {
    &*(BLOB.0.as_ptr().add(352960) as *const [F; 20])
};
/// Initial voltages of `motion_generation.inh`.
static P1_MOTION_GENERATION_INH_V0: &[F; 20] = unsafe {
    &*(BLOB.0.as_ptr().add(353152) as *const [F; 20])
};
const P1_MOTION_GENERATION_INH_LIF: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
    dt: 0.001f64,
    tau_rc: 0.02f64,
    tau_ref: 0.002f64,
    min_voltage: 0.0f64,
    spike: 1000.0f64,
    decay: (-0.04877057549928599f64),
    countdown: 5,
    quiet_x: 0.0f64,
    quiet_s: 0.0f64,
    rest: None,
};
/// Synapses of `motion_generation.from_inh` by pre neuron (CSR offsets).
static G3_OFFSETS: &[u32; 21] = unsafe {
    &*(BLOB.0.as_ptr().add(353344) as *const [u32; 21])
};
/// Post neuron of each synapse.
static G3_POST: &[u32; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(353472) as *const [u32; 400])
};
/// Weight of each synapse.
static G3_WEIGHT: &[F; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(355072) as *const [F; 400])
};
/// Extra delay (steps) of each synapse.
static G3_DELAY: &[u32; 400] = unsafe {
    &*(BLOB.0.as_ptr().add(358272) as *const [u32; 400])
};
/// The model's inputs: set them, then call [`Network::step`]; they hold until changed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// `target` (2 channels); ros_topic = "/pointing/target", ros_field = "data", ros_type = "std_msgs/Float64MultiArray", description = "target relative to the base target, x right and y up, 1 = one correction (25 cm)"
    pub target: [F; 2],
}
impl Inputs {
    pub const ZERO: Inputs = Inputs { target: [0.0; 2] };
}
impl Default for Inputs {
    fn default() -> Self {
        Self::ZERO
    }
}
/// The model's outputs after the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// `command` (3 channels); ros_topic = "/hollie/right_arm/joint_trajectory", ros_field = "positions", ros_type = "trajectory_msgs/JointTrajectory"
    pub command: [F; 3],
}
impl Outputs {
    pub const ZERO: Outputs = Outputs { command: [0.0; 3] };
    /// Table rows of `command`, in channel order.
    pub const COMMAND_ROWS: [&'static str; 3] = [
        "right_arm_shoulder_pitch",
        "right_arm_shoulder_roll",
        "right_arm_elbow",
    ];
    pub const COMMAND_RIGHT_ARM_SHOULDER_PITCH: usize = 0;
    pub const COMMAND_RIGHT_ARM_SHOULDER_ROLL: usize = 1;
    pub const COMMAND_RIGHT_ARM_ELBOW: usize = 2;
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
    /// `weighted` of motion_generation.go_cue -> motion_generation.grid[215] (8 bytes)
    c0_motion_generation_go_cue_motion_generation_grid_215_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] -> displacement[right_arm_shoulder_pitch] (8 bytes)
    c13_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] -> displacement[right_arm_shoulder_pitch] (8 bytes)
    c14_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] -> displacement[right_arm_shoulder_pitch] (8 bytes)
    c15_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] -> displacement[right_arm_shoulder_pitch] (8 bytes)
    c16_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] -> displacement[right_arm_shoulder_pitch] (8 bytes)
    c17_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [F; 1],
    /// `weighted` of displacement[right_arm_shoulder_pitch] -> command[0] (8 bytes)
    c18_displacement_right_arm_shoulder_pitch_command_0_w: [F; 1],
    /// `weighted` of start_pose[right_arm_shoulder_pitch] -> command[0] (8 bytes)
    c19_start_pose_right_arm_shoulder_pitch_command_0_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[base].motor[right_arm_shoulder_roll] -> displacement[right_arm_shoulder_roll] (8 bytes)
    c20_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[up].motor[right_arm_shoulder_roll] -> displacement[right_arm_shoulder_roll] (8 bytes)
    c21_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[down].motor[right_arm_shoulder_roll] -> displacement[right_arm_shoulder_roll] (8 bytes)
    c22_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[left].motor[right_arm_shoulder_roll] -> displacement[right_arm_shoulder_roll] (8 bytes)
    c23_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[right].motor[right_arm_shoulder_roll] -> displacement[right_arm_shoulder_roll] (8 bytes)
    c24_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [F; 1],
    /// `weighted` of displacement[right_arm_shoulder_roll] -> command[1] (8 bytes)
    c25_displacement_right_arm_shoulder_roll_command_1_w: [F; 1],
    /// `weighted` of start_pose[right_arm_shoulder_roll] -> command[1] (8 bytes)
    c26_start_pose_right_arm_shoulder_roll_command_1_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[base].motor[right_arm_elbow] -> displacement[right_arm_elbow] (8 bytes)
    c27_motor_primitives_primitive_base_motor_right_arm_elbow_displacement_right_arm_elbow_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[up].motor[right_arm_elbow] -> displacement[right_arm_elbow] (8 bytes)
    c28_motor_primitives_primitive_up_motor_right_arm_elbow_displacement_right_arm_elbow_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[down].motor[right_arm_elbow] -> displacement[right_arm_elbow] (8 bytes)
    c29_motor_primitives_primitive_down_motor_right_arm_elbow_displacement_right_arm_elbow_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[left].motor[right_arm_elbow] -> displacement[right_arm_elbow] (8 bytes)
    c30_motor_primitives_primitive_left_motor_right_arm_elbow_displacement_right_arm_elbow_w: [F; 1],
    /// `weighted` of motor_primitives.primitive[right].motor[right_arm_elbow] -> displacement[right_arm_elbow] (8 bytes)
    c31_motor_primitives_primitive_right_motor_right_arm_elbow_displacement_right_arm_elbow_w: [F; 1],
    /// `weighted` of displacement[right_arm_elbow] -> command[2] (8 bytes)
    c32_displacement_right_arm_elbow_command_2_w: [F; 1],
    /// `weighted` of start_pose[right_arm_elbow] -> command[2] (8 bytes)
    c33_start_pose_right_arm_elbow_command_2_w: [F; 1],
    /// inputs (`weighted`) of lowpass group 0 (96 bytes)
    lp0_u: [F; 12],
    /// states (outputs) of lowpass group 0 (96 bytes)
    lp0_x: [F; 12],
    /// fused weighted sums of motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] (8 bytes)
    p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[base].motor[right_arm_shoulder_roll] (8 bytes)
    p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[base].motor[right_arm_elbow] (8 bytes)
    p4_motor_primitives_primitive_base_motor_right_arm_elbow_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] (8 bytes)
    p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[up].motor[right_arm_shoulder_roll] (8 bytes)
    p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[up].motor[right_arm_elbow] (8 bytes)
    p7_motor_primitives_primitive_up_motor_right_arm_elbow_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] (8 bytes)
    p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[down].motor[right_arm_shoulder_roll] (8 bytes)
    p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[down].motor[right_arm_elbow] (8 bytes)
    p10_motor_primitives_primitive_down_motor_right_arm_elbow_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] (8 bytes)
    p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[left].motor[right_arm_shoulder_roll] (8 bytes)
    p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[left].motor[right_arm_elbow] (8 bytes)
    p13_motor_primitives_primitive_left_motor_right_arm_elbow_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] (8 bytes)
    p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[right].motor[right_arm_shoulder_roll] (8 bytes)
    p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_acc: [F; 1],
    /// fused weighted sums of motor_primitives.primitive[right].motor[right_arm_elbow] (8 bytes)
    p16_motor_primitives_primitive_right_motor_right_arm_elbow_acc: [F; 1],
    /// input currents of motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] (16 bytes)
    p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_j: [F; 2],
    /// voltages of motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] (16 bytes)
    p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] (2 bytes)
    p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] (16 bytes)
    p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_p: [F; 2],
    /// neurons of motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] that spiked this step (24 bytes)
    p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] (16 bytes)
    p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_j: [F; 2],
    /// voltages of motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] (16 bytes)
    p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] (2 bytes)
    p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] (16 bytes)
    p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_p: [F; 2],
    /// neurons of motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] that spiked this step (24 bytes)
    p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] (16 bytes)
    p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_j: [F; 2],
    /// voltages of motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] (16 bytes)
    p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] (2 bytes)
    p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] (16 bytes)
    p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_p: [F; 2],
    /// neurons of motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] that spiked this step (24 bytes)
    p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] (16 bytes)
    p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_j: [F; 2],
    /// voltages of motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] (16 bytes)
    p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] (2 bytes)
    p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] (16 bytes)
    p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_p: [F; 2],
    /// neurons of motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] that spiked this step (24 bytes)
    p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] (16 bytes)
    p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_j: [F; 2],
    /// voltages of motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] (16 bytes)
    p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] (2 bytes)
    p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] (16 bytes)
    p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_p: [F; 2],
    /// neurons of motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] that spiked this step (24 bytes)
    p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input of displacement[right_arm_shoulder_pitch] (8 bytes)
    n3_displacement_right_arm_shoulder_pitch_in: [F; 1],
    /// output of displacement[right_arm_shoulder_pitch] (8 bytes)
    n3_displacement_right_arm_shoulder_pitch_out: [F; 1],
    /// integrator of displacement[right_arm_shoulder_pitch] (filter 0) (8 bytes)
    n3_displacement_right_arm_shoulder_pitch_acc0: [F; 1],
    /// input of start_pose[right_arm_shoulder_pitch] (0 bytes)
    n4_start_pose_right_arm_shoulder_pitch_in: [F; 0],
    /// output of start_pose[right_arm_shoulder_pitch] (8 bytes)
    n4_start_pose_right_arm_shoulder_pitch_out: [F; 1],
    /// input currents of motor_primitives.primitive[base].motor[right_arm_shoulder_roll] (16 bytes)
    p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_j: [F; 2],
    /// voltages of motor_primitives.primitive[base].motor[right_arm_shoulder_roll] (16 bytes)
    p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[base].motor[right_arm_shoulder_roll] (2 bytes)
    p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[base].motor[right_arm_shoulder_roll] (16 bytes)
    p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_p: [F; 2],
    /// neurons of motor_primitives.primitive[base].motor[right_arm_shoulder_roll] that spiked this step (24 bytes)
    p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[up].motor[right_arm_shoulder_roll] (16 bytes)
    p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_j: [F; 2],
    /// voltages of motor_primitives.primitive[up].motor[right_arm_shoulder_roll] (16 bytes)
    p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[up].motor[right_arm_shoulder_roll] (2 bytes)
    p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[up].motor[right_arm_shoulder_roll] (16 bytes)
    p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_p: [F; 2],
    /// neurons of motor_primitives.primitive[up].motor[right_arm_shoulder_roll] that spiked this step (24 bytes)
    p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[down].motor[right_arm_shoulder_roll] (16 bytes)
    p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_j: [F; 2],
    /// voltages of motor_primitives.primitive[down].motor[right_arm_shoulder_roll] (16 bytes)
    p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[down].motor[right_arm_shoulder_roll] (2 bytes)
    p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[down].motor[right_arm_shoulder_roll] (16 bytes)
    p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_p: [F; 2],
    /// neurons of motor_primitives.primitive[down].motor[right_arm_shoulder_roll] that spiked this step (24 bytes)
    p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[left].motor[right_arm_shoulder_roll] (16 bytes)
    p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_j: [F; 2],
    /// voltages of motor_primitives.primitive[left].motor[right_arm_shoulder_roll] (16 bytes)
    p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[left].motor[right_arm_shoulder_roll] (2 bytes)
    p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[left].motor[right_arm_shoulder_roll] (16 bytes)
    p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_p: [F; 2],
    /// neurons of motor_primitives.primitive[left].motor[right_arm_shoulder_roll] that spiked this step (24 bytes)
    p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[right].motor[right_arm_shoulder_roll] (16 bytes)
    p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_j: [F; 2],
    /// voltages of motor_primitives.primitive[right].motor[right_arm_shoulder_roll] (16 bytes)
    p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[right].motor[right_arm_shoulder_roll] (2 bytes)
    p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[right].motor[right_arm_shoulder_roll] (16 bytes)
    p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_p: [F; 2],
    /// neurons of motor_primitives.primitive[right].motor[right_arm_shoulder_roll] that spiked this step (24 bytes)
    p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input of displacement[right_arm_shoulder_roll] (8 bytes)
    n5_displacement_right_arm_shoulder_roll_in: [F; 1],
    /// output of displacement[right_arm_shoulder_roll] (8 bytes)
    n5_displacement_right_arm_shoulder_roll_out: [F; 1],
    /// integrator of displacement[right_arm_shoulder_roll] (filter 0) (8 bytes)
    n5_displacement_right_arm_shoulder_roll_acc0: [F; 1],
    /// input of start_pose[right_arm_shoulder_roll] (0 bytes)
    n6_start_pose_right_arm_shoulder_roll_in: [F; 0],
    /// output of start_pose[right_arm_shoulder_roll] (8 bytes)
    n6_start_pose_right_arm_shoulder_roll_out: [F; 1],
    /// input currents of motor_primitives.primitive[base].motor[right_arm_elbow] (16 bytes)
    p4_motor_primitives_primitive_base_motor_right_arm_elbow_j: [F; 2],
    /// voltages of motor_primitives.primitive[base].motor[right_arm_elbow] (16 bytes)
    p4_motor_primitives_primitive_base_motor_right_arm_elbow_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[base].motor[right_arm_elbow] (2 bytes)
    p4_motor_primitives_primitive_base_motor_right_arm_elbow_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[base].motor[right_arm_elbow] (16 bytes)
    p4_motor_primitives_primitive_base_motor_right_arm_elbow_p: [F; 2],
    /// neurons of motor_primitives.primitive[base].motor[right_arm_elbow] that spiked this step (24 bytes)
    p4_motor_primitives_primitive_base_motor_right_arm_elbow_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[up].motor[right_arm_elbow] (16 bytes)
    p7_motor_primitives_primitive_up_motor_right_arm_elbow_j: [F; 2],
    /// voltages of motor_primitives.primitive[up].motor[right_arm_elbow] (16 bytes)
    p7_motor_primitives_primitive_up_motor_right_arm_elbow_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[up].motor[right_arm_elbow] (2 bytes)
    p7_motor_primitives_primitive_up_motor_right_arm_elbow_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[up].motor[right_arm_elbow] (16 bytes)
    p7_motor_primitives_primitive_up_motor_right_arm_elbow_p: [F; 2],
    /// neurons of motor_primitives.primitive[up].motor[right_arm_elbow] that spiked this step (24 bytes)
    p7_motor_primitives_primitive_up_motor_right_arm_elbow_spk: snnc_runtime::Spikes<2>,
    /// input currents of motor_primitives.primitive[down].motor[right_arm_elbow] (16 bytes)
    p10_motor_primitives_primitive_down_motor_right_arm_elbow_j: [F; 2],
    /// voltages of motor_primitives.primitive[down].motor[right_arm_elbow] (16 bytes)
    p10_motor_primitives_primitive_down_motor_right_arm_elbow_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[down].motor[right_arm_elbow] (2 bytes)
    p10_motor_primitives_primitive_down_motor_right_arm_elbow_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[down].motor[right_arm_elbow] (16 bytes)
    p10_motor_primitives_primitive_down_motor_right_arm_elbow_p: [F; 2],
    /// neurons of motor_primitives.primitive[down].motor[right_arm_elbow] that spiked this step (24 bytes)
    p10_motor_primitives_primitive_down_motor_right_arm_elbow_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[left].motor[right_arm_elbow] (16 bytes)
    p13_motor_primitives_primitive_left_motor_right_arm_elbow_j: [F; 2],
    /// voltages of motor_primitives.primitive[left].motor[right_arm_elbow] (16 bytes)
    p13_motor_primitives_primitive_left_motor_right_arm_elbow_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[left].motor[right_arm_elbow] (2 bytes)
    p13_motor_primitives_primitive_left_motor_right_arm_elbow_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[left].motor[right_arm_elbow] (16 bytes)
    p13_motor_primitives_primitive_left_motor_right_arm_elbow_p: [F; 2],
    /// neurons of motor_primitives.primitive[left].motor[right_arm_elbow] that spiked this step (24 bytes)
    p13_motor_primitives_primitive_left_motor_right_arm_elbow_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input currents of motor_primitives.primitive[right].motor[right_arm_elbow] (16 bytes)
    p16_motor_primitives_primitive_right_motor_right_arm_elbow_j: [F; 2],
    /// voltages of motor_primitives.primitive[right].motor[right_arm_elbow] (16 bytes)
    p16_motor_primitives_primitive_right_motor_right_arm_elbow_v: [F; 2],
    /// steps left of the refractory periods of motor_primitives.primitive[right].motor[right_arm_elbow] (2 bytes)
    p16_motor_primitives_primitive_right_motor_right_arm_elbow_r: [u8; 2],
    /// factors of the steps that end the refractory periods of motor_primitives.primitive[right].motor[right_arm_elbow] (16 bytes)
    p16_motor_primitives_primitive_right_motor_right_arm_elbow_p: [F; 2],
    /// neurons of motor_primitives.primitive[right].motor[right_arm_elbow] that spiked this step (24 bytes)
    p16_motor_primitives_primitive_right_motor_right_arm_elbow_spk: snnc_runtime::Spikes<
        2,
    >,
    /// input of displacement[right_arm_elbow] (8 bytes)
    n7_displacement_right_arm_elbow_in: [F; 1],
    /// output of displacement[right_arm_elbow] (8 bytes)
    n7_displacement_right_arm_elbow_out: [F; 1],
    /// integrator of displacement[right_arm_elbow] (filter 0) (8 bytes)
    n7_displacement_right_arm_elbow_acc0: [F; 1],
    /// input of start_pose[right_arm_elbow] (0 bytes)
    n8_start_pose_right_arm_elbow_in: [F; 0],
    /// output of start_pose[right_arm_elbow] (8 bytes)
    n8_start_pose_right_arm_elbow_out: [F; 1],
    /// input of command (24 bytes)
    n1_command_in: [F; 3],
    /// input of motion_generation.go_cue (0 bytes)
    n2_motion_generation_go_cue_in: [F; 0],
    /// output of motion_generation.go_cue (8 bytes)
    n2_motion_generation_go_cue_out: [F; 1],
    /// input currents of motion_generation.grid (3200 bytes)
    p0_motion_generation_grid_j: [F; 400],
    /// neuron outputs of motion_generation.grid (3200 bytes)
    p0_motion_generation_grid_out: [F; 400],
    /// voltages of motion_generation.grid (3200 bytes)
    p0_motion_generation_grid_v: [F; 400],
    /// steps left of the refractory periods of motion_generation.grid (400 bytes)
    p0_motion_generation_grid_r: [u8; 400],
    /// factors of the steps that end the refractory periods of motion_generation.grid (3200 bytes)
    p0_motion_generation_grid_p: [F; 400],
    /// neurons of motion_generation.grid that spiked this step (1616 bytes)
    p0_motion_generation_grid_spk: snnc_runtime::Spikes<400>,
    /// arrivals of motion_generation.grid_exc per coming step (6400 bytes)
    g0_arr: snnc_runtime::synapse::Arrivals<F, 400, 2>,
    /// synapse state of motion_generation.grid_exc (3200 bytes)
    g0_x: [F; 400],
    /// arrivals of motion_generation.grid_inh per coming step (3200 bytes)
    g1_arr: snnc_runtime::synapse::Arrivals<F, 400, 1>,
    /// synapse state of motion_generation.grid_inh (3200 bytes)
    g1_x: [F; 400],
    /// arrivals of motion_generation.to_inh per coming step (160 bytes)
    g2_arr: snnc_runtime::synapse::Arrivals<F, 20, 1>,
    /// synapse state of motion_generation.to_inh (160 bytes)
    g2_x: [F; 20],
    /// arrivals of motor_primitives.primitive[base].drive[right_arm_shoulder_pitch] per coming step (16 bytes)
    g4_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[base].drive[right_arm_shoulder_pitch] (16 bytes)
    g4_x: [F; 2],
    /// arrivals of motor_primitives.primitive[base].drive[right_arm_shoulder_roll] per coming step (16 bytes)
    g5_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[base].drive[right_arm_shoulder_roll] (16 bytes)
    g5_x: [F; 2],
    /// arrivals of motor_primitives.primitive[base].drive[right_arm_elbow] per coming step (16 bytes)
    g6_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[base].drive[right_arm_elbow] (16 bytes)
    g6_x: [F; 2],
    /// arrivals of motor_primitives.primitive[up].drive[right_arm_shoulder_pitch] per coming step (16 bytes)
    g7_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[up].drive[right_arm_shoulder_pitch] (16 bytes)
    g7_x: [F; 2],
    /// arrivals of motor_primitives.primitive[up].drive[right_arm_shoulder_roll] per coming step (16 bytes)
    g8_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[up].drive[right_arm_shoulder_roll] (16 bytes)
    g8_x: [F; 2],
    /// arrivals of motor_primitives.primitive[up].drive[right_arm_elbow] per coming step (16 bytes)
    g9_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[up].drive[right_arm_elbow] (16 bytes)
    g9_x: [F; 2],
    /// arrivals of motor_primitives.primitive[down].drive[right_arm_shoulder_pitch] per coming step (16 bytes)
    g10_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[down].drive[right_arm_shoulder_pitch] (16 bytes)
    g10_x: [F; 2],
    /// arrivals of motor_primitives.primitive[down].drive[right_arm_shoulder_roll] per coming step (16 bytes)
    g11_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[down].drive[right_arm_shoulder_roll] (16 bytes)
    g11_x: [F; 2],
    /// arrivals of motor_primitives.primitive[down].drive[right_arm_elbow] per coming step (16 bytes)
    g12_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[down].drive[right_arm_elbow] (16 bytes)
    g12_x: [F; 2],
    /// arrivals of motor_primitives.primitive[left].drive[right_arm_shoulder_pitch] per coming step (16 bytes)
    g13_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[left].drive[right_arm_shoulder_pitch] (16 bytes)
    g13_x: [F; 2],
    /// arrivals of motor_primitives.primitive[left].drive[right_arm_shoulder_roll] per coming step (16 bytes)
    g14_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[left].drive[right_arm_shoulder_roll] (16 bytes)
    g14_x: [F; 2],
    /// arrivals of motor_primitives.primitive[left].drive[right_arm_elbow] per coming step (16 bytes)
    g15_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[left].drive[right_arm_elbow] (16 bytes)
    g15_x: [F; 2],
    /// arrivals of motor_primitives.primitive[right].drive[right_arm_shoulder_pitch] per coming step (16 bytes)
    g16_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[right].drive[right_arm_shoulder_pitch] (16 bytes)
    g16_x: [F; 2],
    /// arrivals of motor_primitives.primitive[right].drive[right_arm_shoulder_roll] per coming step (16 bytes)
    g17_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[right].drive[right_arm_shoulder_roll] (16 bytes)
    g17_x: [F; 2],
    /// arrivals of motor_primitives.primitive[right].drive[right_arm_elbow] per coming step (16 bytes)
    g18_arr: snnc_runtime::synapse::Arrivals<F, 2, 1>,
    /// synapse state of motor_primitives.primitive[right].drive[right_arm_elbow] (16 bytes)
    g18_x: [F; 2],
    /// input currents of motion_generation.inh (160 bytes)
    p1_motion_generation_inh_j: [F; 20],
    /// neuron outputs of motion_generation.inh (160 bytes)
    p1_motion_generation_inh_out: [F; 20],
    /// voltages of motion_generation.inh (160 bytes)
    p1_motion_generation_inh_v: [F; 20],
    /// steps left of the refractory periods of motion_generation.inh (20 bytes)
    p1_motion_generation_inh_r: [u8; 20],
    /// factors of the steps that end the refractory periods of motion_generation.inh (160 bytes)
    p1_motion_generation_inh_p: [F; 20],
    /// neurons of motion_generation.inh that spiked this step (96 bytes)
    p1_motion_generation_inh_spk: snnc_runtime::Spikes<20>,
    /// arrivals of motion_generation.from_inh per coming step (3200 bytes)
    g3_arr: snnc_runtime::synapse::Arrivals<F, 400, 1>,
    /// synapse state of motion_generation.from_inh (3200 bytes)
    g3_x: [F; 400],
    /// value of probe `grid_spikes` this step (3200 bytes)
    probe0_grid_spikes: [F; 400],
    /// value of probe `commands` this step (24 bytes)
    probe1_commands: [F; 3],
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
            c0_motion_generation_go_cue_motion_generation_grid_215_w: [0.0; 1],
            c13_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [0.0; 1],
            c14_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [0.0; 1],
            c15_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [0.0; 1],
            c16_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [0.0; 1],
            c17_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w: [0.0; 1],
            c18_displacement_right_arm_shoulder_pitch_command_0_w: [0.0; 1],
            c19_start_pose_right_arm_shoulder_pitch_command_0_w: [0.0; 1],
            c20_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [0.0; 1],
            c21_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [0.0; 1],
            c22_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [0.0; 1],
            c23_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [0.0; 1],
            c24_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w: [0.0; 1],
            c25_displacement_right_arm_shoulder_roll_command_1_w: [0.0; 1],
            c26_start_pose_right_arm_shoulder_roll_command_1_w: [0.0; 1],
            c27_motor_primitives_primitive_base_motor_right_arm_elbow_displacement_right_arm_elbow_w: [0.0; 1],
            c28_motor_primitives_primitive_up_motor_right_arm_elbow_displacement_right_arm_elbow_w: [0.0; 1],
            c29_motor_primitives_primitive_down_motor_right_arm_elbow_displacement_right_arm_elbow_w: [0.0; 1],
            c30_motor_primitives_primitive_left_motor_right_arm_elbow_displacement_right_arm_elbow_w: [0.0; 1],
            c31_motor_primitives_primitive_right_motor_right_arm_elbow_displacement_right_arm_elbow_w: [0.0; 1],
            c32_displacement_right_arm_elbow_command_2_w: [0.0; 1],
            c33_start_pose_right_arm_elbow_command_2_w: [0.0; 1],
            lp0_u: [0.0; 12],
            lp0_x: [0.0; 12],
            p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_acc: [0.0; 1],
            p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_acc: [0.0; 1],
            p4_motor_primitives_primitive_base_motor_right_arm_elbow_acc: [0.0; 1],
            p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_acc: [0.0; 1],
            p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_acc: [0.0; 1],
            p7_motor_primitives_primitive_up_motor_right_arm_elbow_acc: [0.0; 1],
            p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_acc: [0.0; 1],
            p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_acc: [0.0; 1],
            p10_motor_primitives_primitive_down_motor_right_arm_elbow_acc: [0.0; 1],
            p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_acc: [0.0; 1],
            p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_acc: [0.0; 1],
            p13_motor_primitives_primitive_left_motor_right_arm_elbow_acc: [0.0; 1],
            p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_acc: [0.0; 1],
            p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_acc: [0.0; 1],
            p16_motor_primitives_primitive_right_motor_right_arm_elbow_acc: [0.0; 1],
            p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_j: [0.0; 2],
            p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_v: *P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0,
            p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_r: [0; 2],
            p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_p: [0.0; 2],
            p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes::new(),
            p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_j: [0.0; 2],
            p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_v: *P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0,
            p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_r: [0; 2],
            p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_p: [0.0; 2],
            p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes::new(),
            p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_j: [0.0; 2],
            p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_v: *P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0,
            p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_r: [0; 2],
            p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_p: [0.0; 2],
            p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes::new(),
            p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_j: [0.0; 2],
            p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_v: *P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0,
            p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_r: [0; 2],
            p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_p: [0.0; 2],
            p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes::new(),
            p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_j: [0.0; 2],
            p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_v: *P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0,
            p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_r: [0; 2],
            p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_p: [0.0; 2],
            p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_spk: snnc_runtime::Spikes::new(),
            n3_displacement_right_arm_shoulder_pitch_in: [0.0; 1],
            n3_displacement_right_arm_shoulder_pitch_out: [0.0; 1],
            n3_displacement_right_arm_shoulder_pitch_acc0: [0.0; 1],
            n4_start_pose_right_arm_shoulder_pitch_in: [0.0; 0],
            n4_start_pose_right_arm_shoulder_pitch_out: [0.0; 1],
            p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_j: [0.0; 2],
            p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_v: *P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0,
            p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_r: [0; 2],
            p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_p: [0.0; 2],
            p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes::new(),
            p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_j: [0.0; 2],
            p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_v: *P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0,
            p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_r: [0; 2],
            p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_p: [0.0; 2],
            p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes::new(),
            p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_j: [0.0; 2],
            p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_v: *P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0,
            p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_r: [0; 2],
            p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_p: [0.0; 2],
            p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes::new(),
            p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_j: [0.0; 2],
            p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_v: *P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0,
            p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_r: [0; 2],
            p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_p: [0.0; 2],
            p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes::new(),
            p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_j: [0.0; 2],
            p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_v: *P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0,
            p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_r: [0; 2],
            p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_p: [0.0; 2],
            p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_spk: snnc_runtime::Spikes::new(),
            n5_displacement_right_arm_shoulder_roll_in: [0.0; 1],
            n5_displacement_right_arm_shoulder_roll_out: [0.0; 1],
            n5_displacement_right_arm_shoulder_roll_acc0: [0.0; 1],
            n6_start_pose_right_arm_shoulder_roll_in: [0.0; 0],
            n6_start_pose_right_arm_shoulder_roll_out: [0.0; 1],
            p4_motor_primitives_primitive_base_motor_right_arm_elbow_j: [0.0; 2],
            p4_motor_primitives_primitive_base_motor_right_arm_elbow_v: *P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_V0,
            p4_motor_primitives_primitive_base_motor_right_arm_elbow_r: [0; 2],
            p4_motor_primitives_primitive_base_motor_right_arm_elbow_p: [0.0; 2],
            p4_motor_primitives_primitive_base_motor_right_arm_elbow_spk: snnc_runtime::Spikes::new(),
            p7_motor_primitives_primitive_up_motor_right_arm_elbow_j: [0.0; 2],
            p7_motor_primitives_primitive_up_motor_right_arm_elbow_v: *P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_V0,
            p7_motor_primitives_primitive_up_motor_right_arm_elbow_r: [0; 2],
            p7_motor_primitives_primitive_up_motor_right_arm_elbow_p: [0.0; 2],
            p7_motor_primitives_primitive_up_motor_right_arm_elbow_spk: snnc_runtime::Spikes::new(),
            p10_motor_primitives_primitive_down_motor_right_arm_elbow_j: [0.0; 2],
            p10_motor_primitives_primitive_down_motor_right_arm_elbow_v: *P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_V0,
            p10_motor_primitives_primitive_down_motor_right_arm_elbow_r: [0; 2],
            p10_motor_primitives_primitive_down_motor_right_arm_elbow_p: [0.0; 2],
            p10_motor_primitives_primitive_down_motor_right_arm_elbow_spk: snnc_runtime::Spikes::new(),
            p13_motor_primitives_primitive_left_motor_right_arm_elbow_j: [0.0; 2],
            p13_motor_primitives_primitive_left_motor_right_arm_elbow_v: *P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_V0,
            p13_motor_primitives_primitive_left_motor_right_arm_elbow_r: [0; 2],
            p13_motor_primitives_primitive_left_motor_right_arm_elbow_p: [0.0; 2],
            p13_motor_primitives_primitive_left_motor_right_arm_elbow_spk: snnc_runtime::Spikes::new(),
            p16_motor_primitives_primitive_right_motor_right_arm_elbow_j: [0.0; 2],
            p16_motor_primitives_primitive_right_motor_right_arm_elbow_v: *P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_V0,
            p16_motor_primitives_primitive_right_motor_right_arm_elbow_r: [0; 2],
            p16_motor_primitives_primitive_right_motor_right_arm_elbow_p: [0.0; 2],
            p16_motor_primitives_primitive_right_motor_right_arm_elbow_spk: snnc_runtime::Spikes::new(),
            n7_displacement_right_arm_elbow_in: [0.0; 1],
            n7_displacement_right_arm_elbow_out: [0.0; 1],
            n7_displacement_right_arm_elbow_acc0: [0.0; 1],
            n8_start_pose_right_arm_elbow_in: [0.0; 0],
            n8_start_pose_right_arm_elbow_out: [0.0; 1],
            n1_command_in: [0.0; 3],
            n2_motion_generation_go_cue_in: [0.0; 0],
            n2_motion_generation_go_cue_out: [0.0; 1],
            p0_motion_generation_grid_j: [0.0; 400],
            p0_motion_generation_grid_out: [0.0; 400],
            p0_motion_generation_grid_v: *P0_MOTION_GENERATION_GRID_V0,
            p0_motion_generation_grid_r: [0; 400],
            p0_motion_generation_grid_p: [0.0; 400],
            p0_motion_generation_grid_spk: snnc_runtime::Spikes::new(),
            g0_arr: snnc_runtime::synapse::Arrivals::new(),
            g0_x: [0.0; 400],
            g1_arr: snnc_runtime::synapse::Arrivals::new(),
            g1_x: [0.0; 400],
            g2_arr: snnc_runtime::synapse::Arrivals::new(),
            g2_x: [0.0; 20],
            g4_arr: snnc_runtime::synapse::Arrivals::new(),
            g4_x: [0.0; 2],
            g5_arr: snnc_runtime::synapse::Arrivals::new(),
            g5_x: [0.0; 2],
            g6_arr: snnc_runtime::synapse::Arrivals::new(),
            g6_x: [0.0; 2],
            g7_arr: snnc_runtime::synapse::Arrivals::new(),
            g7_x: [0.0; 2],
            g8_arr: snnc_runtime::synapse::Arrivals::new(),
            g8_x: [0.0; 2],
            g9_arr: snnc_runtime::synapse::Arrivals::new(),
            g9_x: [0.0; 2],
            g10_arr: snnc_runtime::synapse::Arrivals::new(),
            g10_x: [0.0; 2],
            g11_arr: snnc_runtime::synapse::Arrivals::new(),
            g11_x: [0.0; 2],
            g12_arr: snnc_runtime::synapse::Arrivals::new(),
            g12_x: [0.0; 2],
            g13_arr: snnc_runtime::synapse::Arrivals::new(),
            g13_x: [0.0; 2],
            g14_arr: snnc_runtime::synapse::Arrivals::new(),
            g14_x: [0.0; 2],
            g15_arr: snnc_runtime::synapse::Arrivals::new(),
            g15_x: [0.0; 2],
            g16_arr: snnc_runtime::synapse::Arrivals::new(),
            g16_x: [0.0; 2],
            g17_arr: snnc_runtime::synapse::Arrivals::new(),
            g17_x: [0.0; 2],
            g18_arr: snnc_runtime::synapse::Arrivals::new(),
            g18_x: [0.0; 2],
            p1_motion_generation_inh_j: [0.0; 20],
            p1_motion_generation_inh_out: [0.0; 20],
            p1_motion_generation_inh_v: *P1_MOTION_GENERATION_INH_V0,
            p1_motion_generation_inh_r: [0; 20],
            p1_motion_generation_inh_p: [0.0; 20],
            p1_motion_generation_inh_spk: snnc_runtime::Spikes::new(),
            g3_arr: snnc_runtime::synapse::Arrivals::new(),
            g3_x: [0.0; 400],
            probe0_grid_spikes: [0.0; 400],
            probe1_commands: [0.0; 3],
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
        self.c0_motion_generation_go_cue_motion_generation_grid_215_w = [0.0; 1];
        self
            .c13_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w = [0.0; 1];
        self
            .c14_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w = [0.0; 1];
        self
            .c15_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w = [0.0; 1];
        self
            .c16_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w = [0.0; 1];
        self
            .c17_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w = [0.0; 1];
        self.c18_displacement_right_arm_shoulder_pitch_command_0_w = [0.0; 1];
        self.c19_start_pose_right_arm_shoulder_pitch_command_0_w = [0.0; 1];
        self
            .c20_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w = [0.0; 1];
        self
            .c21_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w = [0.0; 1];
        self
            .c22_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w = [0.0; 1];
        self
            .c23_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w = [0.0; 1];
        self
            .c24_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w = [0.0; 1];
        self.c25_displacement_right_arm_shoulder_roll_command_1_w = [0.0; 1];
        self.c26_start_pose_right_arm_shoulder_roll_command_1_w = [0.0; 1];
        self
            .c27_motor_primitives_primitive_base_motor_right_arm_elbow_displacement_right_arm_elbow_w = [0.0; 1];
        self
            .c28_motor_primitives_primitive_up_motor_right_arm_elbow_displacement_right_arm_elbow_w = [0.0; 1];
        self
            .c29_motor_primitives_primitive_down_motor_right_arm_elbow_displacement_right_arm_elbow_w = [0.0; 1];
        self
            .c30_motor_primitives_primitive_left_motor_right_arm_elbow_displacement_right_arm_elbow_w = [0.0; 1];
        self
            .c31_motor_primitives_primitive_right_motor_right_arm_elbow_displacement_right_arm_elbow_w = [0.0; 1];
        self.c32_displacement_right_arm_elbow_command_2_w = [0.0; 1];
        self.c33_start_pose_right_arm_elbow_command_2_w = [0.0; 1];
        self.lp0_u = [0.0; 12];
        self.lp0_x = [0.0; 12];
        self.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_acc = [0.0; 1];
        self.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_acc = [0.0; 1];
        self.p4_motor_primitives_primitive_base_motor_right_arm_elbow_acc = [0.0; 1];
        self.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_acc = [0.0; 1];
        self.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_acc = [0.0; 1];
        self.p7_motor_primitives_primitive_up_motor_right_arm_elbow_acc = [0.0; 1];
        self.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_acc = [0.0; 1];
        self.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_acc = [0.0; 1];
        self.p10_motor_primitives_primitive_down_motor_right_arm_elbow_acc = [0.0; 1];
        self.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_acc = [0.0; 1];
        self.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_acc = [0.0; 1];
        self.p13_motor_primitives_primitive_left_motor_right_arm_elbow_acc = [0.0; 1];
        self.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_acc = [0.0; 1];
        self.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_acc = [0.0; 1];
        self.p16_motor_primitives_primitive_right_motor_right_arm_elbow_acc = [0.0; 1];
        self.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_j = [0.0; 2];
        self.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_v = *P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0;
        self.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_r = [0; 2];
        self.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_p = [0.0; 2];
        self.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_spk = snnc_runtime::Spikes::new();
        self.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_j = [0.0; 2];
        self.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_v = *P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0;
        self.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_r = [0; 2];
        self.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_p = [0.0; 2];
        self.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_spk = snnc_runtime::Spikes::new();
        self.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_j = [0.0; 2];
        self.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_v = *P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0;
        self.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_r = [0; 2];
        self.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_p = [0.0; 2];
        self.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_spk = snnc_runtime::Spikes::new();
        self.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_j = [0.0; 2];
        self.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_v = *P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0;
        self.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_r = [0; 2];
        self.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_p = [0.0; 2];
        self.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_spk = snnc_runtime::Spikes::new();
        self.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_j = [0.0; 2];
        self.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_v = *P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_V0;
        self.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_r = [0; 2];
        self.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_p = [0.0; 2];
        self.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_spk = snnc_runtime::Spikes::new();
        self.n3_displacement_right_arm_shoulder_pitch_in = [0.0; 1];
        self.n3_displacement_right_arm_shoulder_pitch_out = [0.0; 1];
        self.n3_displacement_right_arm_shoulder_pitch_acc0 = [0.0; 1];
        self.n4_start_pose_right_arm_shoulder_pitch_in = [0.0; 0];
        self.n4_start_pose_right_arm_shoulder_pitch_out = [0.0; 1];
        self.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_j = [0.0; 2];
        self.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_v = *P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0;
        self.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_r = [0; 2];
        self.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_p = [0.0; 2];
        self.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_spk = snnc_runtime::Spikes::new();
        self.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_j = [0.0; 2];
        self.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_v = *P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0;
        self.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_r = [0; 2];
        self.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_p = [0.0; 2];
        self.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_spk = snnc_runtime::Spikes::new();
        self.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_j = [0.0; 2];
        self.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_v = *P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0;
        self.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_r = [0; 2];
        self.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_p = [0.0; 2];
        self.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_spk = snnc_runtime::Spikes::new();
        self.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_j = [0.0; 2];
        self.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_v = *P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0;
        self.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_r = [0; 2];
        self.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_p = [0.0; 2];
        self.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_spk = snnc_runtime::Spikes::new();
        self.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_j = [0.0; 2];
        self.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_v = *P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_V0;
        self.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_r = [0; 2];
        self.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_p = [0.0; 2];
        self.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_spk = snnc_runtime::Spikes::new();
        self.n5_displacement_right_arm_shoulder_roll_in = [0.0; 1];
        self.n5_displacement_right_arm_shoulder_roll_out = [0.0; 1];
        self.n5_displacement_right_arm_shoulder_roll_acc0 = [0.0; 1];
        self.n6_start_pose_right_arm_shoulder_roll_in = [0.0; 0];
        self.n6_start_pose_right_arm_shoulder_roll_out = [0.0; 1];
        self.p4_motor_primitives_primitive_base_motor_right_arm_elbow_j = [0.0; 2];
        self.p4_motor_primitives_primitive_base_motor_right_arm_elbow_v = *P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_V0;
        self.p4_motor_primitives_primitive_base_motor_right_arm_elbow_r = [0; 2];
        self.p4_motor_primitives_primitive_base_motor_right_arm_elbow_p = [0.0; 2];
        self.p4_motor_primitives_primitive_base_motor_right_arm_elbow_spk = snnc_runtime::Spikes::new();
        self.p7_motor_primitives_primitive_up_motor_right_arm_elbow_j = [0.0; 2];
        self.p7_motor_primitives_primitive_up_motor_right_arm_elbow_v = *P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_V0;
        self.p7_motor_primitives_primitive_up_motor_right_arm_elbow_r = [0; 2];
        self.p7_motor_primitives_primitive_up_motor_right_arm_elbow_p = [0.0; 2];
        self.p7_motor_primitives_primitive_up_motor_right_arm_elbow_spk = snnc_runtime::Spikes::new();
        self.p10_motor_primitives_primitive_down_motor_right_arm_elbow_j = [0.0; 2];
        self.p10_motor_primitives_primitive_down_motor_right_arm_elbow_v = *P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_V0;
        self.p10_motor_primitives_primitive_down_motor_right_arm_elbow_r = [0; 2];
        self.p10_motor_primitives_primitive_down_motor_right_arm_elbow_p = [0.0; 2];
        self.p10_motor_primitives_primitive_down_motor_right_arm_elbow_spk = snnc_runtime::Spikes::new();
        self.p13_motor_primitives_primitive_left_motor_right_arm_elbow_j = [0.0; 2];
        self.p13_motor_primitives_primitive_left_motor_right_arm_elbow_v = *P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_V0;
        self.p13_motor_primitives_primitive_left_motor_right_arm_elbow_r = [0; 2];
        self.p13_motor_primitives_primitive_left_motor_right_arm_elbow_p = [0.0; 2];
        self.p13_motor_primitives_primitive_left_motor_right_arm_elbow_spk = snnc_runtime::Spikes::new();
        self.p16_motor_primitives_primitive_right_motor_right_arm_elbow_j = [0.0; 2];
        self.p16_motor_primitives_primitive_right_motor_right_arm_elbow_v = *P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_V0;
        self.p16_motor_primitives_primitive_right_motor_right_arm_elbow_r = [0; 2];
        self.p16_motor_primitives_primitive_right_motor_right_arm_elbow_p = [0.0; 2];
        self.p16_motor_primitives_primitive_right_motor_right_arm_elbow_spk = snnc_runtime::Spikes::new();
        self.n7_displacement_right_arm_elbow_in = [0.0; 1];
        self.n7_displacement_right_arm_elbow_out = [0.0; 1];
        self.n7_displacement_right_arm_elbow_acc0 = [0.0; 1];
        self.n8_start_pose_right_arm_elbow_in = [0.0; 0];
        self.n8_start_pose_right_arm_elbow_out = [0.0; 1];
        self.n1_command_in = [0.0; 3];
        self.n2_motion_generation_go_cue_in = [0.0; 0];
        self.n2_motion_generation_go_cue_out = [0.0; 1];
        self.p0_motion_generation_grid_j = [0.0; 400];
        self.p0_motion_generation_grid_out = [0.0; 400];
        self.p0_motion_generation_grid_v = *P0_MOTION_GENERATION_GRID_V0;
        self.p0_motion_generation_grid_r = [0; 400];
        self.p0_motion_generation_grid_p = [0.0; 400];
        self.p0_motion_generation_grid_spk = snnc_runtime::Spikes::new();
        self.g0_arr = snnc_runtime::synapse::Arrivals::new();
        self.g0_x = [0.0; 400];
        self.g1_arr = snnc_runtime::synapse::Arrivals::new();
        self.g1_x = [0.0; 400];
        self.g2_arr = snnc_runtime::synapse::Arrivals::new();
        self.g2_x = [0.0; 20];
        self.g4_arr = snnc_runtime::synapse::Arrivals::new();
        self.g4_x = [0.0; 2];
        self.g5_arr = snnc_runtime::synapse::Arrivals::new();
        self.g5_x = [0.0; 2];
        self.g6_arr = snnc_runtime::synapse::Arrivals::new();
        self.g6_x = [0.0; 2];
        self.g7_arr = snnc_runtime::synapse::Arrivals::new();
        self.g7_x = [0.0; 2];
        self.g8_arr = snnc_runtime::synapse::Arrivals::new();
        self.g8_x = [0.0; 2];
        self.g9_arr = snnc_runtime::synapse::Arrivals::new();
        self.g9_x = [0.0; 2];
        self.g10_arr = snnc_runtime::synapse::Arrivals::new();
        self.g10_x = [0.0; 2];
        self.g11_arr = snnc_runtime::synapse::Arrivals::new();
        self.g11_x = [0.0; 2];
        self.g12_arr = snnc_runtime::synapse::Arrivals::new();
        self.g12_x = [0.0; 2];
        self.g13_arr = snnc_runtime::synapse::Arrivals::new();
        self.g13_x = [0.0; 2];
        self.g14_arr = snnc_runtime::synapse::Arrivals::new();
        self.g14_x = [0.0; 2];
        self.g15_arr = snnc_runtime::synapse::Arrivals::new();
        self.g15_x = [0.0; 2];
        self.g16_arr = snnc_runtime::synapse::Arrivals::new();
        self.g16_x = [0.0; 2];
        self.g17_arr = snnc_runtime::synapse::Arrivals::new();
        self.g17_x = [0.0; 2];
        self.g18_arr = snnc_runtime::synapse::Arrivals::new();
        self.g18_x = [0.0; 2];
        self.p1_motion_generation_inh_j = [0.0; 20];
        self.p1_motion_generation_inh_out = [0.0; 20];
        self.p1_motion_generation_inh_v = *P1_MOTION_GENERATION_INH_V0;
        self.p1_motion_generation_inh_r = [0; 20];
        self.p1_motion_generation_inh_p = [0.0; 20];
        self.p1_motion_generation_inh_spk = snnc_runtime::Spikes::new();
        self.g3_arr = snnc_runtime::synapse::Arrivals::new();
        self.g3_x = [0.0; 400];
        self.probe0_grid_spikes = [0.0; 400];
        self.probe1_commands = [0.0; 3];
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
                    .chain(self.probe0_grid_spikes.iter())
                    .chain(self.probe1_commands.iter()),
            )
        {
            *o = snnc_runtime::Real::to_f64(*v);
        }
    }
    /// Probe `grid_spikes` (Spikes of `motion_generation.grid`) this step.
    pub fn probe_grid_spikes(&self) -> &[F; 400] {
        &self.probe0_grid_spikes
    }
    /// Probe `commands` (Value of `command`) this step.
    pub fn probe_commands(&self) -> &[F; 3] {
        &self.probe1_commands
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
    unsafe fn lif_step<C: snnc_runtime::lif::Count, const N: usize, const M: usize>(
        lif: &snnc_runtime::lif::Lif<F>,
        j: &[F; N],
        v: &mut [F; N],
        r: &mut [C; N],
        p: &mut [F; N],
        out: &mut [F; M],
        spk: &mut snnc_runtime::Spikes<N>,
    ) {
        lif.step(j, v, r, p, out, spk)
    }
    net.steps += 1;
    let t = net.steps as f64 * DT;
    // target (node)
    {
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max(xf[1], 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C1_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max(xf[1], 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C2_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[1 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max(xf[1], 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C3_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[2 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max((-xf[1]), 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C4_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[3 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max((-xf[1]), 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C5_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[4 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max((-xf[1]), 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C6_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[5 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max((-xf[0]), 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C7_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[6 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max((-xf[0]), 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C8_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[7 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max((-xf[0]), 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C9_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[8 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max(xf[0], 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C10_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[9 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max(xf[0], 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C11_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[10 + r] = acc[r];
            }
        }
        {
            let pre: [F; 2] = core::array::from_fn(|r| net.inputs.target[r]);
            let xf: [f64; 2] = pre.map(snnc_runtime::Real::to_f64);
            let pre: [F; 1] = [
                <F as snnc_runtime::Real>::from_f64(
                    (1.0f64 - f64::min(f64::max(xf[0], 0.0f64), 1.0f64)),
                ),
            ];
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C12_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.lp0_u[11 + r] = acc[r];
            }
        }
    }
    // motor_primitives.primitive[base].motor[right_arm_shoulder_pitch] (population, 2 neurons)
    {
        net.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_j = *P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS;
        for r in 0..2 {
            net.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_j[r]
                += net.g4_x[r];
        }
        unsafe {
            lif_step(
                &P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF,
                &net.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_j,
                &mut net
                    .p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_v,
                &mut net
                    .p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_r,
                &mut net
                    .p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_p,
                &mut [],
                &mut net
                    .p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P2_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS,
            &net.p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_spk,
            &mut net
                .p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_acc,
        );
        for r in 0..1 {
            net
                .c13_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r] = net
                .p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_acc[r];
        }
    }
    // motor_primitives.primitive[up].motor[right_arm_shoulder_pitch] (population, 2 neurons)
    {
        net.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_j = *P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS;
        {
            let s = net.lp0_x[0];
            for r in 0..2 {
                net.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_j[r]
                += net.g7_x[r];
        }
        unsafe {
            lif_step(
                &P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF,
                &net.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_j,
                &mut net
                    .p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_v,
                &mut net
                    .p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_r,
                &mut net
                    .p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_p,
                &mut [],
                &mut net
                    .p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P5_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS,
            &net.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_spk,
            &mut net.p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_acc,
        );
        for r in 0..1 {
            net
                .c14_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r] = net
                .p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_acc[r];
        }
    }
    // motor_primitives.primitive[down].motor[right_arm_shoulder_pitch] (population, 2 neurons)
    {
        net.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_j = *P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS;
        {
            let s = net.lp0_x[3];
            for r in 0..2 {
                net
                    .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_j[r]
                += net.g10_x[r];
        }
        unsafe {
            lif_step(
                &P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF,
                &net.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_j,
                &mut net
                    .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_v,
                &mut net
                    .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_r,
                &mut net
                    .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_p,
                &mut [],
                &mut net
                    .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P8_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS,
            &net.p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_spk,
            &mut net
                .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_acc,
        );
        for r in 0..1 {
            net
                .c15_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r] = net
                .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_acc[r];
        }
    }
    // motor_primitives.primitive[left].motor[right_arm_shoulder_pitch] (population, 2 neurons)
    {
        net.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_j = *P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS;
        {
            let s = net.lp0_x[6];
            for r in 0..2 {
                net
                    .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_j[r]
                += net.g13_x[r];
        }
        unsafe {
            lif_step(
                &P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF,
                &net
                    .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_j,
                &mut net
                    .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_v,
                &mut net
                    .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_r,
                &mut net
                    .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_p,
                &mut [],
                &mut net
                    .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P11_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS,
            &net.p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_spk,
            &mut net
                .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_acc,
        );
        for r in 0..1 {
            net
                .c16_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r] = net
                .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_acc[r];
        }
    }
    // motor_primitives.primitive[right].motor[right_arm_shoulder_pitch] (population, 2 neurons)
    {
        net.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_j = *P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_BIAS;
        {
            let s = net.lp0_x[9];
            for r in 0..2 {
                net
                    .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_j[r]
                += net.g16_x[r];
        }
        unsafe {
            lif_step(
                &P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_LIF,
                &net
                    .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_j,
                &mut net
                    .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_v,
                &mut net
                    .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_r,
                &mut net
                    .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_p,
                &mut [],
                &mut net
                    .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P14_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_PITCH_COLS,
            &net.p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_spk,
            &mut net
                .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_acc,
        );
        for r in 0..1 {
            net
                .c17_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r] = net
                .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_acc[r];
        }
    }
    // displacement[right_arm_shoulder_pitch] (node)
    {
        net.n3_displacement_right_arm_shoulder_pitch_in = [0.0; 1];
        for r in 0..1 {
            net.n3_displacement_right_arm_shoulder_pitch_in[r]
                += net
                    .c13_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r];
        }
        for r in 0..1 {
            net.n3_displacement_right_arm_shoulder_pitch_in[r]
                += net
                    .c14_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r];
        }
        for r in 0..1 {
            net.n3_displacement_right_arm_shoulder_pitch_in[r]
                += net
                    .c15_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r];
        }
        for r in 0..1 {
            net.n3_displacement_right_arm_shoulder_pitch_in[r]
                += net
                    .c16_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r];
        }
        for r in 0..1 {
            net.n3_displacement_right_arm_shoulder_pitch_in[r]
                += net
                    .c17_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_displacement_right_arm_shoulder_pitch_w[r];
        }
        for c in 0..1 {
            let mut v = net.n3_displacement_right_arm_shoulder_pitch_in[c];
            if let Some(a) = net.n3_displacement_right_arm_shoulder_pitch_acc0.get_mut(c)
            {
                v = snnc_runtime::filters::integrate(a, 0.001f64, v);
            }
            net.n3_displacement_right_arm_shoulder_pitch_out[c] = v;
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n3_displacement_right_arm_shoulder_pitch_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C18_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c18_displacement_right_arm_shoulder_pitch_command_0_w[r] = acc[r];
            }
        }
    }
    // start_pose[right_arm_shoulder_pitch] (node)
    {
        net.n4_start_pose_right_arm_shoulder_pitch_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n4_start_pose_right_arm_shoulder_pitch_in[i],
        ));
        net.n4_start_pose_right_arm_shoulder_pitch_out[0] = <F as snnc_runtime::Real>::from_f64(
            0.0f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n4_start_pose_right_arm_shoulder_pitch_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C19_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c19_start_pose_right_arm_shoulder_pitch_command_0_w[r] = acc[r];
            }
        }
    }
    // motor_primitives.primitive[base].motor[right_arm_shoulder_roll] (population, 2 neurons)
    {
        net.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_j = *P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS;
        for r in 0..2 {
            net.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_j[r]
                += net.g5_x[r];
        }
        unsafe {
            lif_step(
                &P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF,
                &net.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_j,
                &mut net
                    .p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_v,
                &mut net
                    .p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_r,
                &mut net
                    .p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_p,
                &mut [],
                &mut net
                    .p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P3_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS,
            &net.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_spk,
            &mut net.p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_acc,
        );
        for r in 0..1 {
            net
                .c20_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r] = net
                .p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_acc[r];
        }
    }
    // motor_primitives.primitive[up].motor[right_arm_shoulder_roll] (population, 2 neurons)
    {
        net.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_j = *P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS;
        {
            let s = net.lp0_x[1];
            for r in 0..2 {
                net.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_j[r]
                += net.g8_x[r];
        }
        unsafe {
            lif_step(
                &P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF,
                &net.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_j,
                &mut net
                    .p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_v,
                &mut net
                    .p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_r,
                &mut net
                    .p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_p,
                &mut [],
                &mut net
                    .p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P6_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS,
            &net.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_spk,
            &mut net.p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_acc,
        );
        for r in 0..1 {
            net
                .c21_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r] = net
                .p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_acc[r];
        }
    }
    // motor_primitives.primitive[down].motor[right_arm_shoulder_roll] (population, 2 neurons)
    {
        net.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_j = *P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS;
        {
            let s = net.lp0_x[4];
            for r in 0..2 {
                net.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_j[r]
                += net.g11_x[r];
        }
        unsafe {
            lif_step(
                &P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF,
                &net.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_j,
                &mut net
                    .p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_v,
                &mut net
                    .p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_r,
                &mut net
                    .p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_p,
                &mut [],
                &mut net
                    .p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P9_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS,
            &net.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_spk,
            &mut net.p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_acc,
        );
        for r in 0..1 {
            net
                .c22_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r] = net
                .p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_acc[r];
        }
    }
    // motor_primitives.primitive[left].motor[right_arm_shoulder_roll] (population, 2 neurons)
    {
        net.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_j = *P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS;
        {
            let s = net.lp0_x[7];
            for r in 0..2 {
                net
                    .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_j[r]
                += net.g14_x[r];
        }
        unsafe {
            lif_step(
                &P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF,
                &net.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_j,
                &mut net
                    .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_v,
                &mut net
                    .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_r,
                &mut net
                    .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_p,
                &mut [],
                &mut net
                    .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P12_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS,
            &net.p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_spk,
            &mut net
                .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_acc,
        );
        for r in 0..1 {
            net
                .c23_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r] = net
                .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_acc[r];
        }
    }
    // motor_primitives.primitive[right].motor[right_arm_shoulder_roll] (population, 2 neurons)
    {
        net.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_j = *P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_BIAS;
        {
            let s = net.lp0_x[10];
            for r in 0..2 {
                net
                    .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_j[r]
                    += s;
            }
        }
        for r in 0..2 {
            net.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_j[r]
                += net.g17_x[r];
        }
        unsafe {
            lif_step(
                &P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_LIF,
                &net
                    .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_j,
                &mut net
                    .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_v,
                &mut net
                    .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_r,
                &mut net
                    .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_p,
                &mut [],
                &mut net
                    .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P15_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_SHOULDER_ROLL_COLS,
            &net.p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_spk,
            &mut net
                .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_acc,
        );
        for r in 0..1 {
            net
                .c24_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r] = net
                .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_acc[r];
        }
    }
    // displacement[right_arm_shoulder_roll] (node)
    {
        net.n5_displacement_right_arm_shoulder_roll_in = [0.0; 1];
        for r in 0..1 {
            net.n5_displacement_right_arm_shoulder_roll_in[r]
                += net
                    .c20_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r];
        }
        for r in 0..1 {
            net.n5_displacement_right_arm_shoulder_roll_in[r]
                += net
                    .c21_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r];
        }
        for r in 0..1 {
            net.n5_displacement_right_arm_shoulder_roll_in[r]
                += net
                    .c22_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r];
        }
        for r in 0..1 {
            net.n5_displacement_right_arm_shoulder_roll_in[r]
                += net
                    .c23_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r];
        }
        for r in 0..1 {
            net.n5_displacement_right_arm_shoulder_roll_in[r]
                += net
                    .c24_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_displacement_right_arm_shoulder_roll_w[r];
        }
        for c in 0..1 {
            let mut v = net.n5_displacement_right_arm_shoulder_roll_in[c];
            if let Some(a) = net.n5_displacement_right_arm_shoulder_roll_acc0.get_mut(c)
            {
                v = snnc_runtime::filters::integrate(a, 0.001f64, v);
            }
            net.n5_displacement_right_arm_shoulder_roll_out[c] = v;
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n5_displacement_right_arm_shoulder_roll_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C25_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c25_displacement_right_arm_shoulder_roll_command_1_w[r] = acc[r];
            }
        }
    }
    // start_pose[right_arm_shoulder_roll] (node)
    {
        net.n6_start_pose_right_arm_shoulder_roll_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n6_start_pose_right_arm_shoulder_roll_in[i],
        ));
        net.n6_start_pose_right_arm_shoulder_roll_out[0] = <F as snnc_runtime::Real>::from_f64(
            0.1f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n6_start_pose_right_arm_shoulder_roll_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C26_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c26_start_pose_right_arm_shoulder_roll_command_1_w[r] = acc[r];
            }
        }
    }
    // motor_primitives.primitive[base].motor[right_arm_elbow] (population, 2 neurons)
    {
        net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_j = *P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_BIAS;
        for r in 0..2 {
            net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_j[r]
                += net.g6_x[r];
        }
        unsafe {
            lif_step(
                &P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_LIF,
                &net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_j,
                &mut net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_v,
                &mut net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_r,
                &mut net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_p,
                &mut [],
                &mut net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P4_MOTOR_PRIMITIVES_PRIMITIVE_BASE_MOTOR_RIGHT_ARM_ELBOW_COLS,
            &net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_spk,
            &mut net.p4_motor_primitives_primitive_base_motor_right_arm_elbow_acc,
        );
        for r in 0..1 {
            net
                .c27_motor_primitives_primitive_base_motor_right_arm_elbow_displacement_right_arm_elbow_w[r] = net
                .p4_motor_primitives_primitive_base_motor_right_arm_elbow_acc[r];
        }
    }
    // motor_primitives.primitive[up].motor[right_arm_elbow] (population, 2 neurons)
    {
        net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_j = *P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_BIAS;
        {
            let s = net.lp0_x[2];
            for r in 0..2 {
                net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_j[r] += s;
            }
        }
        for r in 0..2 {
            net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_j[r]
                += net.g9_x[r];
        }
        unsafe {
            lif_step(
                &P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_LIF,
                &net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_j,
                &mut net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_v,
                &mut net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_r,
                &mut net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_p,
                &mut [],
                &mut net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P7_MOTOR_PRIMITIVES_PRIMITIVE_UP_MOTOR_RIGHT_ARM_ELBOW_COLS,
            &net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_spk,
            &mut net.p7_motor_primitives_primitive_up_motor_right_arm_elbow_acc,
        );
        for r in 0..1 {
            net
                .c28_motor_primitives_primitive_up_motor_right_arm_elbow_displacement_right_arm_elbow_w[r] = net
                .p7_motor_primitives_primitive_up_motor_right_arm_elbow_acc[r];
        }
    }
    // motor_primitives.primitive[down].motor[right_arm_elbow] (population, 2 neurons)
    {
        net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_j = *P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_BIAS;
        {
            let s = net.lp0_x[5];
            for r in 0..2 {
                net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_j[r] += s;
            }
        }
        for r in 0..2 {
            net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_j[r]
                += net.g12_x[r];
        }
        unsafe {
            lif_step(
                &P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_LIF,
                &net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_j,
                &mut net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_v,
                &mut net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_r,
                &mut net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_p,
                &mut [],
                &mut net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P10_MOTOR_PRIMITIVES_PRIMITIVE_DOWN_MOTOR_RIGHT_ARM_ELBOW_COLS,
            &net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_spk,
            &mut net.p10_motor_primitives_primitive_down_motor_right_arm_elbow_acc,
        );
        for r in 0..1 {
            net
                .c29_motor_primitives_primitive_down_motor_right_arm_elbow_displacement_right_arm_elbow_w[r] = net
                .p10_motor_primitives_primitive_down_motor_right_arm_elbow_acc[r];
        }
    }
    // motor_primitives.primitive[left].motor[right_arm_elbow] (population, 2 neurons)
    {
        net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_j = *P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_BIAS;
        {
            let s = net.lp0_x[8];
            for r in 0..2 {
                net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_j[r] += s;
            }
        }
        for r in 0..2 {
            net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_j[r]
                += net.g15_x[r];
        }
        unsafe {
            lif_step(
                &P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_LIF,
                &net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_j,
                &mut net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_v,
                &mut net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_r,
                &mut net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_p,
                &mut [],
                &mut net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P13_MOTOR_PRIMITIVES_PRIMITIVE_LEFT_MOTOR_RIGHT_ARM_ELBOW_COLS,
            &net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_spk,
            &mut net.p13_motor_primitives_primitive_left_motor_right_arm_elbow_acc,
        );
        for r in 0..1 {
            net
                .c30_motor_primitives_primitive_left_motor_right_arm_elbow_displacement_right_arm_elbow_w[r] = net
                .p13_motor_primitives_primitive_left_motor_right_arm_elbow_acc[r];
        }
    }
    // motor_primitives.primitive[right].motor[right_arm_elbow] (population, 2 neurons)
    {
        net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_j = *P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_BIAS;
        {
            let s = net.lp0_x[11];
            for r in 0..2 {
                net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_j[r] += s;
            }
        }
        for r in 0..2 {
            net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_j[r]
                += net.g18_x[r];
        }
        unsafe {
            lif_step(
                &P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_LIF,
                &net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_j,
                &mut net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_v,
                &mut net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_r,
                &mut net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_p,
                &mut [],
                &mut net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_spk,
            );
        }
        snnc_runtime::decode::spikes(
            P16_MOTOR_PRIMITIVES_PRIMITIVE_RIGHT_MOTOR_RIGHT_ARM_ELBOW_COLS,
            &net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_spk,
            &mut net.p16_motor_primitives_primitive_right_motor_right_arm_elbow_acc,
        );
        for r in 0..1 {
            net
                .c31_motor_primitives_primitive_right_motor_right_arm_elbow_displacement_right_arm_elbow_w[r] = net
                .p16_motor_primitives_primitive_right_motor_right_arm_elbow_acc[r];
        }
    }
    // displacement[right_arm_elbow] (node)
    {
        net.n7_displacement_right_arm_elbow_in = [0.0; 1];
        for r in 0..1 {
            net.n7_displacement_right_arm_elbow_in[r]
                += net
                    .c27_motor_primitives_primitive_base_motor_right_arm_elbow_displacement_right_arm_elbow_w[r];
        }
        for r in 0..1 {
            net.n7_displacement_right_arm_elbow_in[r]
                += net
                    .c28_motor_primitives_primitive_up_motor_right_arm_elbow_displacement_right_arm_elbow_w[r];
        }
        for r in 0..1 {
            net.n7_displacement_right_arm_elbow_in[r]
                += net
                    .c29_motor_primitives_primitive_down_motor_right_arm_elbow_displacement_right_arm_elbow_w[r];
        }
        for r in 0..1 {
            net.n7_displacement_right_arm_elbow_in[r]
                += net
                    .c30_motor_primitives_primitive_left_motor_right_arm_elbow_displacement_right_arm_elbow_w[r];
        }
        for r in 0..1 {
            net.n7_displacement_right_arm_elbow_in[r]
                += net
                    .c31_motor_primitives_primitive_right_motor_right_arm_elbow_displacement_right_arm_elbow_w[r];
        }
        for c in 0..1 {
            let mut v = net.n7_displacement_right_arm_elbow_in[c];
            if let Some(a) = net.n7_displacement_right_arm_elbow_acc0.get_mut(c) {
                v = snnc_runtime::filters::integrate(a, 0.001f64, v);
            }
            net.n7_displacement_right_arm_elbow_out[c] = v;
        }
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n7_displacement_right_arm_elbow_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C32_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c32_displacement_right_arm_elbow_command_2_w[r] = acc[r];
            }
        }
    }
    // start_pose[right_arm_elbow] (node)
    {
        net.n8_start_pose_right_arm_elbow_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n8_start_pose_right_arm_elbow_in[i],
        ));
        net.n8_start_pose_right_arm_elbow_out[0] = <F as snnc_runtime::Real>::from_f64(
            0.3f64,
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n8_start_pose_right_arm_elbow_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C33_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c33_start_pose_right_arm_elbow_command_2_w[r] = acc[r];
            }
        }
    }
    // command (node)
    {
        net.n1_command_in = [0.0; 3];
        net.n1_command_in[0]
            += net.c18_displacement_right_arm_shoulder_pitch_command_0_w[0];
        net.n1_command_in[0]
            += net.c19_start_pose_right_arm_shoulder_pitch_command_0_w[0];
        net.n1_command_in[1]
            += net.c25_displacement_right_arm_shoulder_roll_command_1_w[0];
        net.n1_command_in[1]
            += net.c26_start_pose_right_arm_shoulder_roll_command_1_w[0];
        net.n1_command_in[2] += net.c32_displacement_right_arm_elbow_command_2_w[0];
        net.n1_command_in[2] += net.c33_start_pose_right_arm_elbow_command_2_w[0];
        net.outputs.command = net.n1_command_in;
    }
    // motion_generation.go_cue (node)
    {
        net.n2_motion_generation_go_cue_in = [0.0; 0];
        let x: [f64; 0] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(
            net.n2_motion_generation_go_cue_in[i],
        ));
        net.n2_motion_generation_go_cue_out[0] = <F as snnc_runtime::Real>::from_f64(
            (if f64::from(f64::from(t >= 0.1f64) != 0.0 && f64::from(t < 0.11f64) != 0.0)
                != 0.0
            {
                1.0f64
            } else {
                0.0f64
            }),
        );
        {
            let pre: [F; 1] = core::array::from_fn(|r| {
                net.n2_motion_generation_go_cue_out[r]
            });
            let mut acc = [0.0; 1];
            snnc_runtime::decode::dense(C0_COLS, &pre, &mut acc);
            for r in 0..1 {
                net.c0_motion_generation_go_cue_motion_generation_grid_215_w[r] = acc[r];
            }
        }
    }
    // motion_generation.grid (population, 400 neurons)
    {
        net.p0_motion_generation_grid_j = *P0_MOTION_GENERATION_GRID_BIAS;
        net.p0_motion_generation_grid_j[215]
            += net.c0_motion_generation_go_cue_motion_generation_grid_215_w[0];
        for r in 0..400 {
            net.p0_motion_generation_grid_j[r] += net.g0_x[r];
        }
        for r in 0..400 {
            net.p0_motion_generation_grid_j[r] += net.g1_x[r];
        }
        for r in 0..400 {
            net.p0_motion_generation_grid_j[r] += net.g3_x[r];
        }
        unsafe {
            lif_step(
                &P0_MOTION_GENERATION_GRID_LIF,
                &net.p0_motion_generation_grid_j,
                &mut net.p0_motion_generation_grid_v,
                &mut net.p0_motion_generation_grid_r,
                &mut net.p0_motion_generation_grid_p,
                &mut net.p0_motion_generation_grid_out,
                &mut net.p0_motion_generation_grid_spk,
            );
        }
        net.g0_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G0_OFFSETS,
                G0_POST,
                G0_WEIGHT,
                G0_DELAY,
            );
        net.g1_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G1_OFFSETS,
                G1_POST,
                G1_WEIGHT,
                G1_DELAY,
            );
        net.g2_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G2_OFFSETS,
                G2_POST,
                G2_WEIGHT,
                G2_DELAY,
            );
        net.g4_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G4_OFFSETS,
                G4_POST,
                G4_WEIGHT,
                G4_DELAY,
            );
        net.g5_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G5_OFFSETS,
                G5_POST,
                G5_WEIGHT,
                G5_DELAY,
            );
        net.g6_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G6_OFFSETS,
                G6_POST,
                G6_WEIGHT,
                G6_DELAY,
            );
        net.g7_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G7_OFFSETS,
                G7_POST,
                G7_WEIGHT,
                G7_DELAY,
            );
        net.g8_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G8_OFFSETS,
                G8_POST,
                G8_WEIGHT,
                G8_DELAY,
            );
        net.g9_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G9_OFFSETS,
                G9_POST,
                G9_WEIGHT,
                G9_DELAY,
            );
        net.g10_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G10_OFFSETS,
                G10_POST,
                G10_WEIGHT,
                G10_DELAY,
            );
        net.g11_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G11_OFFSETS,
                G11_POST,
                G11_WEIGHT,
                G11_DELAY,
            );
        net.g12_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G12_OFFSETS,
                G12_POST,
                G12_WEIGHT,
                G12_DELAY,
            );
        net.g13_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G13_OFFSETS,
                G13_POST,
                G13_WEIGHT,
                G13_DELAY,
            );
        net.g14_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G14_OFFSETS,
                G14_POST,
                G14_WEIGHT,
                G14_DELAY,
            );
        net.g15_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G15_OFFSETS,
                G15_POST,
                G15_WEIGHT,
                G15_DELAY,
            );
        net.g16_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G16_OFFSETS,
                G16_POST,
                G16_WEIGHT,
                G16_DELAY,
            );
        net.g17_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G17_OFFSETS,
                G17_POST,
                G17_WEIGHT,
                G17_DELAY,
            );
        net.g18_arr
            .deliver(
                net.steps,
                &net.p0_motion_generation_grid_out,
                G18_OFFSETS,
                G18_POST,
                G18_WEIGHT,
                G18_DELAY,
            );
    }
    // motion_generation.inh (population, 20 neurons)
    {
        net.p1_motion_generation_inh_j = *P1_MOTION_GENERATION_INH_BIAS;
        for r in 0..20 {
            net.p1_motion_generation_inh_j[r] += net.g2_x[r];
        }
        unsafe {
            lif_step(
                &P1_MOTION_GENERATION_INH_LIF,
                &net.p1_motion_generation_inh_j,
                &mut net.p1_motion_generation_inh_v,
                &mut net.p1_motion_generation_inh_r,
                &mut net.p1_motion_generation_inh_p,
                &mut net.p1_motion_generation_inh_out,
                &mut net.p1_motion_generation_inh_spk,
            );
        }
        net.g3_arr
            .deliver(
                net.steps,
                &net.p1_motion_generation_inh_out,
                G3_OFFSETS,
                G3_POST,
                G3_WEIGHT,
                G3_DELAY,
            );
    }
    snnc_runtime::synapse::lowpass(
        0.9048374180359595f64,
        0.09516258196404043f64,
        &mut net.lp0_x,
        &net.lp0_u,
    );
    let w = net.g0_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.6065306597126334f64,
        0.3934693402873666f64,
        &mut net.g0_x,
        &w,
    );
    let w = net.g1_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g1_x,
        &w,
    );
    let w = net.g2_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g2_x,
        &w,
    );
    let w = net.g4_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g4_x,
        &w,
    );
    let w = net.g5_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g5_x,
        &w,
    );
    let w = net.g6_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g6_x,
        &w,
    );
    let w = net.g7_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g7_x,
        &w,
    );
    let w = net.g8_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g8_x,
        &w,
    );
    let w = net.g9_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g9_x,
        &w,
    );
    let w = net.g10_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g10_x,
        &w,
    );
    let w = net.g11_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g11_x,
        &w,
    );
    let w = net.g12_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g12_x,
        &w,
    );
    let w = net.g13_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g13_x,
        &w,
    );
    let w = net.g14_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g14_x,
        &w,
    );
    let w = net.g15_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g15_x,
        &w,
    );
    let w = net.g16_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g16_x,
        &w,
    );
    let w = net.g17_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g17_x,
        &w,
    );
    let w = net.g18_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g18_x,
        &w,
    );
    let w = net.g3_arr.take(net.steps);
    snnc_runtime::synapse::lowpass(
        0.8187307530779818f64,
        0.18126924692201815f64,
        &mut net.g3_x,
        &w,
    );
    // probe `grid_spikes`
    {
        let raw: [F; 400] = core::array::from_fn(|r| {
            net.p0_motion_generation_grid_out[r]
        });
        net.probe0_grid_spikes = raw;
    }
    // probe `commands`
    {
        let raw: [F; 3] = core::array::from_fn(|r| net.outputs.command[r]);
        net.probe1_commands = raw;
    }
}
impl snnc_runtime::Model for Network {
    const NAME: &'static str = NAME;
    const DT: f64 = DT;
    const NEURONS: usize = 450;
    const INPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[
        snnc_runtime::Channel {
            input: "target",
            size: 2,
            index: 0,
            label: None,
        },
        snnc_runtime::Channel {
            input: "target",
            size: 2,
            index: 1,
            label: None,
        },
    ];
    const OUTPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[
        snnc_runtime::Channel {
            input: "command",
            size: 3,
            index: 0,
            label: Some("right_arm_shoulder_pitch"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 3,
            index: 1,
            label: Some("right_arm_shoulder_roll"),
        },
        snnc_runtime::Channel {
            input: "command",
            size: 3,
            index: 2,
            label: Some("right_arm_elbow"),
        },
    ];
    const INPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "target",
            size: 2,
            labels: &[],
            meta: &[
                ("ros_topic", "/pointing/target"),
                ("ros_field", "data"),
                ("ros_type", "std_msgs/Float64MultiArray"),
                (
                    "description",
                    "target relative to the base target, x right and y up, 1 = one correction (25 cm)",
                ),
            ],
        },
    ];
    const OUTPUTS: &'static [snnc_runtime::Port] = &[
        snnc_runtime::Port {
            name: "command",
            size: 3,
            labels: &[
                "right_arm_shoulder_pitch",
                "right_arm_shoulder_roll",
                "right_arm_elbow",
            ],
            meta: &[
                ("ros_topic", "/hollie/right_arm/joint_trajectory"),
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
            c if c < 2 => {
                if let Some(x) = self.inputs.target.get_mut(c - 0) {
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
        let lists: [usize; 17] = [
            self
                .p2_motor_primitives_primitive_base_motor_right_arm_shoulder_pitch_spk
                .len(),
            self
                .p5_motor_primitives_primitive_up_motor_right_arm_shoulder_pitch_spk
                .len(),
            self
                .p8_motor_primitives_primitive_down_motor_right_arm_shoulder_pitch_spk
                .len(),
            self
                .p11_motor_primitives_primitive_left_motor_right_arm_shoulder_pitch_spk
                .len(),
            self
                .p14_motor_primitives_primitive_right_motor_right_arm_shoulder_pitch_spk
                .len(),
            self
                .p3_motor_primitives_primitive_base_motor_right_arm_shoulder_roll_spk
                .len(),
            self
                .p6_motor_primitives_primitive_up_motor_right_arm_shoulder_roll_spk
                .len(),
            self
                .p9_motor_primitives_primitive_down_motor_right_arm_shoulder_roll_spk
                .len(),
            self
                .p12_motor_primitives_primitive_left_motor_right_arm_shoulder_roll_spk
                .len(),
            self
                .p15_motor_primitives_primitive_right_motor_right_arm_shoulder_roll_spk
                .len(),
            self.p4_motor_primitives_primitive_base_motor_right_arm_elbow_spk.len(),
            self.p7_motor_primitives_primitive_up_motor_right_arm_elbow_spk.len(),
            self.p10_motor_primitives_primitive_down_motor_right_arm_elbow_spk.len(),
            self.p13_motor_primitives_primitive_left_motor_right_arm_elbow_spk.len(),
            self.p16_motor_primitives_primitive_right_motor_right_arm_elbow_spk.len(),
            self.p0_motion_generation_grid_spk.len(),
            self.p1_motion_generation_inh_spk.len(),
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
