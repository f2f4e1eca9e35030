//! The binary as a user deploys it: copied out of the checkout into an empty folder, run with a
//! clean environment, on the library built into it; and configured by a file, variables and
//! flags, in that order of strength.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use agent::session::bundled_server::BundledServer;

/// The built binary, copied into a fresh empty folder, run from there with nothing of the
/// checkout or of the user's home in its environment.
struct Deployed {
    dir: tempfile::TempDir,
    binary: PathBuf,
}

impl Deployed {
    fn new() -> Deployed {
        let dir = tempfile::tempdir().unwrap();
        let binary = dir.path().join("odyssey");
        std::fs::copy(env!("CARGO_BIN_EXE_odyssey"), &binary).unwrap();
        std::fs::create_dir(dir.path().join("home")).unwrap();
        let deployed = Deployed { dir, binary };
        deployed.wait_until_executable();
        deployed
    }

    /// Other tests of this process spawn children all the time; one forked while the copy's
    /// file was open for writing holds that descriptor until it execs, and until then running
    /// the copy fails with ETXTBSY (CI saw it once). Once one run has started, no process holds
    /// it open any more and none can again, so only this first run needs to wait.
    fn wait_until_executable(&self) {
        for _ in 0..100 {
            match self.command(&["--help"]).output() {
                Err(error) if error.kind() == std::io::ErrorKind::ExecutableFileBusy => {
                    std::thread::sleep(std::time::Duration::from_millis(50))
                }
                result => {
                    result.expect("the copied binary runs");
                    return;
                }
            }
        }
        panic!("the copied binary stayed busy (ETXTBSY) for 5 s");
    }

    fn command(&self, args: &[&str]) -> Command {
        let mut command = Command::new(&self.binary);
        command
            .args(args)
            .current_dir(self.dir.path())
            .env_clear()
            .env("HOME", self.dir.path().join("home"));
        command
    }

    fn run(&self, args: &[&str]) -> Output {
        self.command(args).output().expect("the copied binary runs")
    }
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[track_caller]
fn succeeded(output: &Output) -> String {
    assert!(
        output.status.success(),
        "exit {:?}\nstdout:\n{}\nstderr:\n{}",
        output.status,
        text(&output.stdout),
        text(&output.stderr)
    );
    text(&output.stdout)
}

/// The checkout this test was built in, as the binary would hold it.
fn checkout() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .canonicalize()
        .unwrap()
        .display()
        .to_string()
}

#[test]
fn a_copied_binary_runs_on_its_built_in_library_with_no_checkout_and_holds_none_of_its_paths() {
    let deployed = Deployed::new();

    let bytes = std::fs::read(&deployed.binary).unwrap();
    let checkout = checkout();
    let at = bytes
        .windows(checkout.len())
        .position(|window| window == checkout.as_bytes());
    assert_eq!(
        at.map(|at| text(
            &bytes[at.saturating_sub(40)..(at + checkout.len() + 80).min(bytes.len())]
        )),
        None,
        "the binary holds the checkout's path {checkout}"
    );

    let version = succeeded(&deployed.run(&["--version"]));
    assert!(
        version.contains("built-in library: ") && version.contains(" skill files, "),
        "{version}"
    );

    let list = deployed.run(&["skills", "list"]);
    let stdout = succeeded(&list);
    assert!(
        stdout.contains("mineDiamond") && stdout.contains("craftCraftingTable"),
        "{stdout}"
    );
    assert!(
        text(&list.stderr)
            .contains("skills from <built-in> (odyssey's own library, inside the binary"),
        "{}",
        text(&list.stderr)
    );

    let check = succeeded(&deployed.run(&["check"]));
    assert!(check.contains(" 0 errors"), "{check}");

    let plan = succeeded(&deployed.run(&["plan", "mineDiamond"]));
    for step in ["craftCraftingTable", "craftIronPickaxe", "mineDiamond"] {
        assert!(plan.contains(step), "{step} is not in the plan:\n{plan}");
    }

    // The embedding model is looked for where it could be, its absence said once.
    let search = deployed.run(&["skills", "search", "get some wood"]);
    let stderr = text(&search.stderr);
    assert_eq!(
        stderr.matches("no embedding model found").count(),
        1,
        "{stderr}"
    );
    assert!(stderr.contains("ranked by BM25"), "{stderr}");
    assert!(
        succeeded(&search).contains("mineWoodLog"),
        "{}",
        text(&search.stdout)
    );

    // Without --server it says that the bundled server belongs to a checkout.
    let exec = deployed.run(&["exec", "collectDirt", "1"]);
    assert_eq!(exec.status.code(), Some(2), "{}", text(&exec.stderr));
    assert!(
        text(&exec.stderr).contains("bundled test server is not at")
            && text(&exec.stderr).contains("give --server HOST:PORT"),
        "{}",
        text(&exec.stderr)
    );

    let server = BundledServer::start().unwrap();
    let report = succeeded(&deployed.run(&[
        "exec",
        "collectDirt",
        "1",
        "--server",
        &server.address(),
        "--account",
        "deployed",
    ]));
    let report: serde_json::Value = serde_json::from_str(&report).unwrap();
    assert_eq!(report["success"], true, "{report}");
    assert_eq!(
        crate::support::count_of(&report["inventory_after"], "dirt"),
        1,
        "{report}"
    );
}

#[test]
fn the_built_in_library_exports_as_files_that_load_and_extend_it() {
    let deployed = Deployed::new();
    let export = deployed.run(&["skills", "export", "skills"]);
    assert!(
        text(&export.stderr).contains("skill files of the built-in library"),
        "{}",
        text(&export.stderr)
    );
    succeeded(&export);
    let exported = deployed.dir.path().join("skills");
    let builtin_count = std::fs::read_dir(&exported).unwrap().count();
    assert!(builtin_count > 200, "{builtin_count} files");
    // A second export keeps the user's edits unless told otherwise.
    std::fs::write(exported.join("collectDirt.js"), "// edited\n").unwrap();
    let again = deployed.run(&["skills", "export", "skills"]);
    assert_eq!(again.status.code(), Some(2));
    assert!(
        text(&again.stderr).contains(".js exists (give --force to overwrite it)"),
        "{}",
        text(&again.stderr)
    );
    assert_eq!(
        std::fs::read_to_string(exported.join("collectDirt.js")).unwrap(),
        "// edited\n"
    );
    succeeded(&deployed.run(&["skills", "export", "skills", "--force"]));
    assert_ne!(
        std::fs::read_to_string(exported.join("collectDirt.js")).unwrap(),
        "// edited\n"
    );

    let check = succeeded(&deployed.run(&["check", "--skills", "skills"]));
    assert!(check.contains(" 0 errors"), "{check}");
    // `builtin` beside a folder of one's own extends the library instead of replacing it.
    let mine = deployed.dir.path().join("mine");
    std::fs::create_dir(&mine).unwrap();
    std::fs::write(mine.join("waveHello.js"), "skill({ description: \"Says hello.\" });\nasync function waveHello(bot) {\n  bot.chat(\"hello\");\n}\n").unwrap();
    let both =
        succeeded(&deployed.run(&["skills", "list", "--skills", "builtin", "--skills", "mine"]));
    assert!(
        both.contains("waveHello") && both.contains("mineDiamond"),
        "{both}"
    );
    let alone = succeeded(&deployed.run(&["skills", "list", "--skills", "mine"]));
    assert!(
        alone.contains("waveHello") && !alone.contains("mineDiamond"),
        "{alone}"
    );
}

#[test]
fn flags_beat_variables_which_beat_the_config_file() {
    let deployed = Deployed::new();
    // Nothing listens on these ports: the error names the server each run chose.
    std::fs::write(
        deployed.dir.path().join("odyssey.toml"),
        "server = \"127.0.0.1:1\"\n[timeouts]\nexec = 5\n",
    )
    .unwrap();
    let tried = |command: &mut Command| text(&command.output().unwrap().stderr);
    assert!(
        tried(&mut deployed.command(&["exec", "collectDirt"]))
            .contains("cannot connect to 127.0.0.1:1:"),
        "the file in the working directory"
    );
    let from_env = tried(
        deployed
            .command(&["exec", "collectDirt"])
            .env("ODYSSEY_SERVER", "127.0.0.1:2"),
    );
    assert!(
        from_env.contains("cannot connect to 127.0.0.1:2:"),
        "{from_env}"
    );
    let from_flag = tried(
        deployed
            .command(&["exec", "collectDirt", "--server", "127.0.0.1:3"])
            .env("ODYSSEY_SERVER", "127.0.0.1:2"),
    );
    assert!(
        from_flag.contains("cannot connect to 127.0.0.1:3:"),
        "{from_flag}"
    );

    // `odyssey config` shows each key's value and where it came from, secrets masked; a list
    // in a variable splits like PATH.
    std::fs::write(
        deployed.dir.path().join("other.toml"),
        "account = \"Steve\"\n\n[inspector]\naddress = \"127.0.0.1:8080\"\ntoken = \"s3cret\"\n",
    )
    .unwrap();
    let config = deployed
        .command(&["config", "--config", "other.toml"])
        .env("ODYSSEY_SKILLS", "builtin:/srv/mine")
        .env("ODYSSEY_LLM_URL", "http://127.0.0.1:11434/v1")
        .output()
        .unwrap();
    let config = succeeded(&config);
    assert!(config.contains("# config file: other.toml"), "{config}");
    assert!(
        config.contains("account = \"Steve\"  # from other.toml:1"),
        "{config}"
    );
    assert!(
        config.contains("inspector.token = \"********\"  # from other.toml:5"),
        "{config}"
    );
    assert!(!config.contains("s3cret"), "{config}");
    assert!(
        config.contains("llm.url = \"http://127.0.0.1:11434/v1\"  # from $ODYSSEY_LLM_URL"),
        "{config}"
    );
    assert!(
        config.contains("timeouts.exec = 120  # odyssey's default"),
        "{config}"
    );
    assert!(config.contains("# llm.api_key_env is not set"), "{config}");
    let listed = deployed
        .command(&["skills", "list"])
        .env("ODYSSEY_SKILLS", "builtin:mine-missing")
        .output()
        .unwrap();
    assert_eq!(listed.status.code(), Some(2));
    assert!(
        text(&listed.stderr).contains("mine-missing"),
        "the second folder of the variable is read: {}",
        text(&listed.stderr)
    );

    // A bad file is refused with its name, line and key, before anything runs.
    std::fs::write(
        deployed.dir.path().join("bad.toml"),
        "server = \"127.0.0.1:1\"\n[llm]\ntimeout = 0\n",
    )
    .unwrap();
    let bad = deployed.run(&["exec", "collectDirt", "--config", "bad.toml"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        text(&bad.stderr).contains("bad.toml:3: llm.timeout: 0 is not a duration"),
        "{}",
        text(&bad.stderr)
    );
    let missing = deployed
        .command(&["check"])
        .env("ODYSSEY_CONFIG", "nowhere.toml")
        .output()
        .unwrap();
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        text(&missing.stderr).contains("nowhere.toml: cannot read"),
        "{}",
        text(&missing.stderr)
    );
}
