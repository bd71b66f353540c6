fn main() -> std::process::ExitCode {
    snnc_cli::main()
}
