//! Every diagnostic code with a one-line explanation (`snnc explain CODE`). A test keeps
//! this list and the codes used in the compiler in step.

pub const CODES: &[(&str, &str)] = &[
    ("E0001", "a file cannot be read (missing, a directory, no permission)"),
    ("E0002", "a file is not UTF-8 text"),
    ("E0003", "a file is too large or contains NUL bytes"),
    ("E0004", "`compile --out` names a directory that holds files snnc did not write (use --force)"),
    ("E0009", "internal error: snnc generated code it cannot format (a bug; please report it)"),
    ("E0101", "syntax error: the text does not follow the grammar"),
    ("E0102", "brackets or expressions nested too deeply, or an expression too long"),
    ("E0103", "an unterminated string or block comment"),
    ("E0104", "an unknown escape in a string (the escapes are \\n, \\t, \\\" and \\\\)"),
    ("E0201", "`use` files form a cycle"),
    ("E0211", "a table file is not valid TOML"),
    ("E0212", "a table row or table has no such field"),
    ("E0213", "a dataset file is missing or has no header"),
    ("E0214", "a dataset column names no model input"),
    ("E0215", "a table number is not finite (nan, inf), or two rows have the same name"),
    ("E0216", "`--dataset NAME=PATH` names no dataset of the model"),
    ("E0301", "unknown name, object, function or template"),
    ("E0302", "a name is declared twice, or is reserved"),
    ("E0303", "a name refers to the wrong kind of thing"),
    ("E0304", "a path member does not exist or cannot follow"),
    ("E0305", "a constant is defined in terms of itself"),
    ("E0306", "functions or templates recurse without end"),
    ("E0401", "units do not match (time, frequency, plain number)"),
    ("E0402", "sizes do not match (dimensions, vector lengths, transforms)"),
    ("E0403", "a value has the wrong type"),
    ("E0404", "a number is out of range (sizes, limits, overflow)"),
    ("E0405", "an index is out of range"),
    ("E0406", "an index must be known at compile time"),
    ("E0407", "an argument is unknown, repeated or misplaced"),
    ("E0408", "the number of arguments is wrong, or a required one is missing"),
    ("E0501", "unknown property"),
    ("E0502", "a property is missing, repeated, or conflicts with another"),
    ("E0503", "a property value is not valid in this place"),
    ("E0504", "a training step's dataset holds no sample, more than can be held, or lasts too long"),
    (
        "E0505",
        "a training step cannot do its job on this network (a go-cue that never starts, activity that never ends)",
    ),
    ("E0602", "a declaration stands where it is not allowed"),
    ("E0701", "connections form a loop with no synapse or delay"),
    ("E0801", "an ensemble has a zero-length encoder"),
    ("E0802", "a neuron's max rate and intercept admit no gain and bias"),
    ("E0803", "a decoded function is not finite at some evaluation points"),
    ("E0804", "decoders cannot be solved (no activity, or a singular system)"),
    ("E0805", "an ensemble is too large to build in the memory or time snnc allows itself"),
    ("E0901", "a CSV file is malformed"),
    ("E0902", "a CSV column names no model input"),
    ("E0903", "a CSV value is not a finite number, or times decrease"),
    ("W0001", "an input is never used"),
    ("W0002", "an output is never driven"),
    ("W0003", "a simulation produced a NaN or infinite value (an input far out of range)"),
    ("W0004", "an input value is beyond f32's range (an f32 run reads it as infinite)"),
];

pub fn explain(code: &str) -> Option<&'static str> {
    CODES.iter().find(|(c, _)| c.eq_ignore_ascii_case(code)).map(|(_, e)| *e)
}

#[cfg(test)]
mod tests {
    use super::CODES;
    use std::collections::BTreeSet;

    fn used_codes(dir: &std::path::Path, out: &mut BTreeSet<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                used_codes(&p, out);
            } else if p.extension().is_some_and(|e| e == "rs") && !p.ends_with("codes.rs") {
                let text = std::fs::read_to_string(&p).unwrap();
                for (i, _) in text.match_indices('"') {
                    let code = text.get(i + 1..i + 6).unwrap_or("");
                    let is_code = code.len() == 5
                        && (code.starts_with('E') || code.starts_with('W'))
                        && code[1..].bytes().all(|b| b.is_ascii_digit())
                        && text.get(i + 6..i + 7) == Some("\"");
                    if is_code {
                        out.insert(code.to_string());
                    }
                }
            }
        }
    }

    #[test]
    fn every_used_code_is_listed_and_every_listed_code_used() {
        let mut used = BTreeSet::new();
        used_codes(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), &mut used);
        let listed: BTreeSet<String> = CODES.iter().map(|(c, _)| c.to_string()).collect();
        assert_eq!(used, listed);
    }
}
