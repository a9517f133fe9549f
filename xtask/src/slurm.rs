//! The `slurm` phase of `cargo xtask test` (also `cargo xtask slurm-test` alone): a real
//! single-node Slurm on localhost runs a sweep as a job array, and the collected table must
//! equal the local `mrsim sweep run --jobs 2` table byte for byte (docs/sweeps.md).
//!
//! slurm-wlm and munge are installed from Debian when missing (setup.rs). Everything the
//! daemons write is under target/slurm/: the munge key, slurm.conf, state, spool, logs,
//! sockets. munged, slurmctld and slurmd run in the foreground as our children and are
//! stopped by PID when the phase ends, also when it fails ([`Daemons`]'s Drop).

use std::fs;
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};

use crate::util::{exec, probe, shown};
use crate::{Ctx, setup, test};

/// How long the array may take to run (it takes seconds; a hung daemon must not hang CI).
const ARRAY_TIMEOUT: Duration = Duration::from_secs(300);
/// How long each daemon may take to answer after it starts.
const START_TIMEOUT: Duration = Duration::from_secs(30);

/// The daemons this phase started, stopped by PID (SIGTERM, then SIGKILL after 5 s) on drop.
struct Daemons {
    children: Vec<(&'static str, Child)>,
}

impl Daemons {
    fn start(&mut self, name: &'static str, cmd: &mut Command, log: &Path) -> Result<()> {
        let out =
            fs::File::create(log).with_context(|| format!("cannot create {}", log.display()))?;
        let err = out.try_clone()?;
        eprintln!("$ {}", shown(cmd));
        let child = cmd
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            .spawn()
            .with_context(|| format!("cannot start {name}"))?;
        self.children.push((name, child));
        Ok(())
    }

    /// Fails when a daemon has already exited (its log says why).
    fn check_alive(&mut self, logs: &Path) -> Result<()> {
        for (name, child) in &mut self.children {
            if let Some(status) = child.try_wait()? {
                let log = fs::read_to_string(logs.join(format!("{name}.out"))).unwrap_or_default();
                let tail: Vec<&str> = log.lines().rev().take(5).collect();
                bail!(
                    "{name} exited ({status}); last lines of target/slurm/log/{name}.out: {}",
                    tail.into_iter().rev().collect::<Vec<_>>().join(" | ")
                );
            }
        }
        Ok(())
    }
}

impl Drop for Daemons {
    fn drop(&mut self) {
        // Last started first: slurmd, slurmctld, munged.
        for (name, child) in self.children.iter_mut().rev() {
            if child.try_wait().ok().flatten().is_some() {
                continue;
            }
            let pid = child.id().to_string();
            let _ = Command::new("kill").args(["-TERM", &pid]).status();
            let t0 = Instant::now();
            while t0.elapsed() < Duration::from_secs(5) {
                if child.try_wait().ok().flatten().is_some() {
                    break;
                }
                std::thread::sleep(Duration::from_millis(50));
            }
            if child.try_wait().ok().flatten().is_none() {
                let _ = child.kill();
            }
            let _ = child.wait();
            eprintln!("slurm: stopped {name} (pid {pid})");
        }
    }
}

fn which(name: &str) -> Option<PathBuf> {
    ["/usr/sbin", "/usr/bin", "/sbin", "/bin"]
        .iter()
        .map(|d| Path::new(d).join(name))
        .find(|p| p.is_file())
}

/// The Slurm and munge programs, installed from Debian when missing.
fn programs() -> Result<()> {
    let needed = [
        "munged",
        "slurmctld",
        "slurmd",
        "sbatch",
        "squeue",
        "scancel",
    ];
    if needed.iter().all(|n| which(n).is_some()) {
        return Ok(());
    }
    setup::install_packages(
        &["slurm-wlm", "munge"],
        "Slurm and munge (the job-array test of mrsim sweep)",
    )?;
    if let Some(missing) = needed.iter().find(|n| which(n).is_none()) {
        bail!("slurm-wlm and munge were installed but `{missing}` is not in /usr/sbin or /usr/bin");
    }
    Ok(())
}

fn free_port() -> Result<u16> {
    Ok(TcpListener::bind("127.0.0.1:0")?.local_addr()?.port())
}

/// CPUs and MiB of memory of this machine, as slurmd would detect them.
fn node_size() -> Result<(usize, u64)> {
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    let meminfo = fs::read_to_string("/proc/meminfo").context("cannot read /proc/meminfo")?;
    let kib: u64 = meminfo
        .lines()
        .find_map(|l| l.strip_prefix("MemTotal:"))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .context("no MemTotal in /proc/meminfo")?;
    // A little under the total: slurmd refuses a node that claims more than it has.
    Ok((cpus, kib / 1024 * 95 / 100))
}

fn slurm_conf(dir: &Path, host: &str, ports: (u16, u16), cpus: usize, mem: u64) -> String {
    let d = dir.display();
    format!(
        "# Written by cargo xtask test (phase slurm): one node on localhost, everything in {d}.\n\
         ClusterName=mrsimtest\n\
         SlurmctldHost={host}(127.0.0.1)\n\
         SlurmUser=root\n\
         SlurmdUser=root\n\
         AuthType=auth/munge\n\
         AuthInfo=socket={d}/run/munge.socket\n\
         CredType=cred/munge\n\
         SlurmctldPort={ctld}\n\
         SlurmdPort={slurmd}\n\
         StateSaveLocation={d}/state\n\
         SlurmdSpoolDir={d}/spool\n\
         SlurmctldPidFile={d}/run/slurmctld.pid\n\
         SlurmdPidFile={d}/run/slurmd.pid\n\
         SlurmctldLogFile={d}/log/slurmctld.log\n\
         SlurmdLogFile={d}/log/slurmd.log\n\
         ProctrackType=proctrack/linuxproc\n\
         TaskPlugin=task/none\n\
         SelectType=select/cons_tres\n\
         SelectTypeParameters=CR_CPU\n\
         SchedulerType=sched/backfill\n\
         MpiDefault=none\n\
         SwitchType=switch/none\n\
         JobAcctGatherType=jobacct_gather/none\n\
         AccountingStorageType=accounting_storage/none\n\
         ReturnToService=2\n\
         SlurmctldTimeout=30\n\
         SlurmdTimeout=30\n\
         MaxArraySize=1001\n\
         NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost CPUs={cpus} RealMemory={mem} State=UNKNOWN\n\
         PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n",
        ctld = ports.0,
        slurmd = ports.1,
    )
}

/// The sweep both runs use: robotenis 1 s, 2 ball speeds x 4 camera noise seeds, the tracking
/// error's RMS and maximum after 0.5 s and the ball's final x (its height is constant on the
/// circle, so x is the column that differs between speeds).
fn plan(system: &Path) -> String {
    format!(
        "# The plan of cargo xtask test's slurm phase.\n\
         system = \"{}\"\n\
         stop = 1\n\
         [fixed]\n\"camera.noise\" = true\n\
         [[parameter]]\nname = \"ball.circle_speed\"\nvalues = [0.5, 1.5]\n\
         [[parameter]]\nname = \"camera.seed\"\nrange = {{ from = 1, to = 4 }}\n\
         [[metric]]\nname = \"rms_e\"\nkind = \"rms\"\nsignal = \"tracking_error\"\nafter = 0.5\n\
         [[metric]]\nname = \"max_e\"\nkind = \"max\"\nsignal = \"tracking_error\"\nafter = 0.5\n\
         [[metric]]\nname = \"ball_x\"\nkind = \"final\"\nsignal = \"ball.p[1]\"\n",
        system.display()
    )
}

/// The packaged robotenis.ssp: target/fmus' (cargo xtask fmus) when there, else the tests'
/// native one (fmu_packaging::testing builds it).
pub fn robotenis(ctx: &Ctx) -> Result<PathBuf> {
    let shipped = ctx.fmu_dir().join("robotenis.ssp");
    if shipped.is_file() {
        return Ok(shipped);
    }
    fmu_packaging::testing::folder()
        .map(|d| d.join("robotenis.ssp"))
        .map_err(|e| anyhow::anyhow!("robotenis.ssp for the sweep: {e}"))
}

/// The release mrsim, built when missing or older than its sources would be cargo's business:
/// `cargo build --release -p mrsim` is cheap when it is up to date.
pub fn mrsim(ctx: &Ctx) -> Result<PathBuf> {
    exec(
        Command::new(&ctx.cargo)
            .args(["build", "--release", "-p", "mrsim"])
            .current_dir(&ctx.root),
    )?;
    test::mrsim_bin(ctx).context("the mrsim crate has no binary target")
}

pub fn run(ctx: &Ctx) -> Result<()> {
    let started = Instant::now();
    if !cfg!(target_os = "linux") {
        bail!("the Slurm test runs on Linux only (Debian's slurm-wlm)");
    }
    let mrsim = mrsim(ctx)?;
    let system = robotenis(ctx)?;
    programs()?;
    let dir = ctx.target().join("slurm");
    if dir.exists() {
        fs::remove_dir_all(&dir).with_context(|| format!("cannot clear {}", ctx.show(&dir)))?;
    }
    for sub in ["etc", "state", "spool", "log", "run", "munge"] {
        fs::create_dir_all(dir.join(sub))?;
    }
    let dir = dir.canonicalize()?;
    let (logs, run) = (dir.join("log"), dir.join("run"));

    // munge: a fresh random key (1024 bytes, mode 0400), socket and state under target/slurm.
    let key = dir.join("munge").join("munge.key");
    let mut bytes = vec![0u8; 1024];
    {
        use std::io::Read;
        fs::File::open("/dev/urandom")?.read_exact(&mut bytes)?;
    }
    fs::write(&key, &bytes)?;
    use std::os::unix::fs::PermissionsExt;
    fs::set_permissions(&key, fs::Permissions::from_mode(0o400))?;
    fs::set_permissions(dir.join("munge"), fs::Permissions::from_mode(0o700))?;

    let host = probe(Command::new("hostname").arg("-s"))
        .map(|h| h.trim().to_string())
        .filter(|h| !h.is_empty())
        .context("`hostname -s` printed nothing")?;
    let (cpus, mem) = node_size()?;
    let ports = (free_port()?, free_port()?);
    let conf = dir.join("etc").join("slurm.conf");
    fs::write(&conf, slurm_conf(&dir, &host, ports, cpus, mem))?;
    println!(
        "slurm: one node `localhost` ({cpus} CPUs, {mem} MiB), controller on {host}:{}, files in {}",
        ports.0,
        ctx.show(&dir)
    );

    let mut daemons = Daemons {
        children: Vec::new(),
    };
    daemons.start(
        "munged",
        Command::new(which("munged").context("munged")?)
            .arg("--foreground")
            .arg("--force")
            .arg(format!("--key-file={}", key.display()))
            .arg(format!("--socket={}", run.join("munge.socket").display()))
            .arg(format!("--pid-file={}", run.join("munged.pid").display()))
            .arg(format!("--log-file={}", logs.join("munged.log").display()))
            .arg(format!(
                "--seed-file={}",
                dir.join("munge").join("munged.seed").display()
            )),
        &logs.join("munged.out"),
    )?;
    wait_for(&mut daemons, &logs, "munge socket", || {
        run.join("munge.socket").exists()
    })?;
    let slurm_env = |cmd: &mut Command| {
        cmd.env("SLURM_CONF", &conf);
    };
    let mut ctld = Command::new(which("slurmctld").context("slurmctld")?);
    ctld.args(["-D", "-c", "-f"]).arg(&conf);
    slurm_env(&mut ctld);
    daemons.start("slurmctld", &mut ctld, &logs.join("slurmctld.out"))?;
    let mut slurmd = Command::new(which("slurmd").context("slurmd")?);
    slurmd.args(["-D", "-N", "localhost", "-f"]).arg(&conf);
    slurm_env(&mut slurmd);
    daemons.start("slurmd", &mut slurmd, &logs.join("slurmd.out"))?;
    wait_for(&mut daemons, &logs, "the node to be idle", || {
        let mut sinfo = Command::new("sinfo");
        sinfo.args(["-h", "-N", "-o", "%T"]);
        slurm_env(&mut sinfo);
        probe(&mut sinfo).is_some_and(|s| s.trim() == "idle")
    })?;
    let up = started.elapsed();

    // The plan, the sbatch script and the array.
    let plan_path = dir.join("plan.toml");
    fs::write(&plan_path, plan(&system))?;
    let array_out = dir.join("array");
    exec(
        Command::new(&mrsim)
            .args(["sweep", "plan"])
            .arg(&plan_path)
            .args(["--slurm", "--tasks", "2", "--chunk", "2", "--out"])
            .arg(&array_out),
    )?;
    let script = array_out.join("sweep.sbatch");
    let mut sbatch = Command::new("sbatch");
    sbatch.arg("--parsable").arg(&script);
    slurm_env(&mut sbatch);
    let job = probe(&mut sbatch)
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .with_context(|| format!("`{}` failed", shown(&sbatch)))?;
    println!("slurm: submitted job array {job} ({})", ctx.show(&script));
    let t_array = Instant::now();
    let finished = wait_for_job(&mut daemons, &logs, &job, slurm_env);
    if finished.is_err() {
        let mut scancel = Command::new("scancel");
        scancel.arg(&job);
        slurm_env(&mut scancel);
        let _ = scancel.status();
    }
    finished?;
    let array_time = t_array.elapsed();
    exec(
        Command::new(&mrsim)
            .args(["sweep", "collect"])
            .arg(&array_out),
    )?;

    // The same plan on this machine, two processes at a time.
    let local_out = dir.join("local");
    let t_local = Instant::now();
    exec(
        Command::new(&mrsim)
            .args(["sweep", "run"])
            .arg(&plan_path)
            .args(["--jobs", "2", "--out"])
            .arg(&local_out),
    )?;
    let local_time = t_local.elapsed();
    let a = fs::read(array_out.join("summary.csv"))?;
    let b = fs::read(local_out.join("summary.csv"))?;
    if a != b {
        bail!(
            "the Slurm table {} differs from the local one {}",
            ctx.show(&array_out.join("summary.csv")),
            ctx.show(&local_out.join("summary.csv"))
        );
    }
    let rows = String::from_utf8_lossy(&a).lines().count() - 1;
    let ok = String::from_utf8_lossy(&a).matches(",ok,0,").count();
    if ok != rows {
        bail!(
            "{} of {rows} variants are not ok in {}",
            rows - ok,
            ctx.show(&array_out)
        );
    }
    drop(daemons);
    println!(
        "slurm: the job array's table equals the local run's byte for byte ({rows} variants, {} bytes); \
         daemons up in {:.1}s, array {:.1}s, local --jobs 2 {:.1}s, phase {:.1}s",
        a.len(),
        up.as_secs_f64(),
        array_time.as_secs_f64(),
        local_time.as_secs_f64(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

fn wait_for(
    daemons: &mut Daemons,
    logs: &Path,
    what: &str,
    mut ready: impl FnMut() -> bool,
) -> Result<()> {
    let t0 = Instant::now();
    while !ready() {
        daemons.check_alive(logs)?;
        if t0.elapsed() > START_TIMEOUT {
            bail!(
                "slurm: waited {}s for {what}; see the logs in {}",
                START_TIMEOUT.as_secs(),
                logs.display()
            );
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    Ok(())
}

/// Polls squeue until job `job` has left the queue (bounded by [`ARRAY_TIMEOUT`]).
fn wait_for_job(
    daemons: &mut Daemons,
    logs: &Path,
    job: &str,
    slurm_env: impl Fn(&mut Command),
) -> Result<()> {
    let t0 = Instant::now();
    loop {
        daemons.check_alive(logs)?;
        let mut squeue = Command::new("squeue");
        squeue.args(["-h", "-j", job, "-o", "%i %T"]);
        slurm_env(&mut squeue);
        // squeue fails for a job id the controller has already forgotten: done either way.
        match probe(&mut squeue) {
            Some(s) if !s.trim().is_empty() => {}
            _ => return Ok(()),
        }
        if t0.elapsed() > ARRAY_TIMEOUT {
            bail!(
                "slurm: job {job} still queued or running after {}s; see {}",
                ARRAY_TIMEOUT.as_secs(),
                logs.display()
            );
        }
        std::thread::sleep(Duration::from_millis(250));
    }
}
