//! Links graded in worker processes: each worker is `texel check --worker`
//! (one GPU device, made once), reading one link a line on stdin and
//! answering each with a [`Graded`] as a line of JSON. A link gets
//! `timeout` seconds: a worker that takes longer (a student's endless loop
//! on a driver without a watchdog) is killed, the link fails with the
//! reason, and a new worker takes the next link. `jobs` workers run at once.

use super::grade::{Graded, Rules};
use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// What a worker is handed: a link and its place in the file.
#[derive(serde::Serialize, serde::Deserialize)]
pub struct Job {
    pub line: usize,
    pub link: String,
}

/// How the workers are started.
#[derive(Clone)]
pub struct Workers {
    pub adapter: Option<String>,
    pub rules: Rules,
    pub timeout: Duration,
    pub jobs: usize,
    /// The verdicts' language (the UI's is a thread's own: the threads here have none).
    pub language: crate::i18n::Language,
}

/// One worker process and the lines it answers.
struct Worker {
    child: Child,
    stdin: ChildStdin,
    answers: Receiver<String>,
}

impl Worker {
    fn start(workers: &Workers) -> Result<Self, String> {
        let exe = std::env::current_exe().map_err(|err| format!("finding the texel binary: {err}"))?;
        let mut command = Command::new(exe);
        command.args(["check", "--worker", "--lang", workers.language.code()]);
        if let Some(adapter) = &workers.adapter {
            command.args(["--adapter", adapter]);
        }
        let rules = serde_json::to_string(&workers.rules).map_err(|err| err.to_string())?;
        command.env(RULES_VARIABLE, rules);
        quiet_display_probe(&mut command);
        let mut child = command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|err| format!("starting a worker: {err}"))?;
        let (Some(stdin), Some(stdout)) = (child.stdin.take(), child.stdout.take()) else {
            let _ = child.kill();
            return Err("a worker without its pipes".to_owned());
        };
        let (send, answers) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        Ok(Self { child, stdin, answers })
    }

    /// Grades `job`, or says why it could not (`Err(true)`: the worker is spent).
    fn grade(&mut self, job: &Job, timeout: Duration) -> Result<Graded, (String, bool)> {
        let line = serde_json::to_string(job).map_err(|err| (err.to_string(), false))?;
        writeln!(self.stdin, "{line}")
            .and_then(|()| self.stdin.flush())
            .map_err(|err| (format!("a worker stopped: {err}"), true))?;
        match self.answers.recv_timeout(timeout) {
            Ok(answer) => serde_json::from_str(&answer).map_err(|err| (format!("a worker's answer: {err}"), true)),
            Err(RecvTimeoutError::Timeout) => Err((
                format!("the check took longer than {} s (--timeout), so it was stopped", timeout.as_secs_f64()),
                true,
            )),
            Err(RecvTimeoutError::Disconnected) => {
                Err(("the check crashed its worker (a GPU fault?)".to_owned(), true))
            }
        }
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The environment variable that hands a worker the rules.
pub const RULES_VARIABLE: &str = "TEXEL_CHECK_RULES";

/// Grades `links` (line, link) in `workers.jobs` worker processes, in order.
pub fn grade_all(links: Vec<(usize, String)>, workers: &Workers) -> Vec<Graded> {
    let count = links.len();
    let queue = Arc::new(Mutex::new(links.into_iter().enumerate().collect::<std::collections::VecDeque<_>>()));
    let results = Arc::new(Mutex::new(vec![None; count]));
    let threads: Vec<_> = (0..workers.jobs.clamp(1, count.max(1)))
        .map(|_| {
            let (queue, results, workers) = (Arc::clone(&queue), Arc::clone(&results), workers.clone());
            std::thread::spawn(move || {
                let mut worker: Option<Worker> = None;
                loop {
                    let next = queue.lock().ok().and_then(|mut queue| queue.pop_front());
                    let Some((index, (line, link))) = next else { break };
                    let graded = match worker.take().map_or_else(|| Worker::start(&workers), Ok) {
                        Ok(mut running) => match running.grade(&Job { line, link: link.clone() }, workers.timeout) {
                            Ok(graded) => {
                                worker = Some(running);
                                graded
                            }
                            Err((reason, spent)) => {
                                if !spent {
                                    worker = Some(running);
                                }
                                Graded::failed(line, &link, reason)
                            }
                        },
                        Err(reason) => Graded::failed(line, &link, reason),
                    };
                    if let Ok(mut results) = results.lock() {
                        results[index] = Some(graded);
                    }
                }
            })
        })
        .collect();
    for thread in threads {
        let _ = thread.join();
    }
    // The workers' display-probe folder (`quiet_display_probe`), if one was made.
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        let _ = std::fs::remove_dir_all(runtime_dir());
    }
    let results = Arc::try_unwrap(results).map(|m| m.into_inner().unwrap_or_default()).unwrap_or_default();
    results.into_iter().flatten().collect()
}

/// The worker's side: a link a line on stdin, a [`Graded`] a line on stdout.
pub fn serve(adapter: Option<String>) -> anyhow::Result<()> {
    let rules: Rules = match std::env::var(RULES_VARIABLE) {
        Ok(json) => serde_json::from_str(&json)?,
        Err(_) => Rules::default(),
    };
    let mut pictures = super::grade::Pictures::new(adapter);
    let stdout = std::io::stdout();
    for line in std::io::stdin().lock().lines() {
        let job: Job = serde_json::from_str(&line?)?;
        let graded = super::grade::grade(job.line, &job.link, &rules, &mut pictures);
        let mut out = stdout.lock();
        writeln!(out, "{}", serde_json::to_string(&graded)?)?;
        out.flush()?;
    }
    Ok(())
}

/// The private runtime folder of this run's workers.
fn runtime_dir() -> std::path::PathBuf {
    std::env::temp_dir().join(format!("texel-check-runtime-{}", std::process::id()))
}

/// Without a session's `XDG_RUNTIME_DIR` (a CI runner, an autograder), the
/// Vulkan loader's Wayland probe prints an error a link at a time: a
/// private directory of the worker's own keeps stderr clean.
fn quiet_display_probe(command: &mut Command) {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some() {
        return;
    }
    let dir = runtime_dir();
    #[cfg(unix)]
    let made = {
        use std::os::unix::fs::DirBuilderExt;
        std::fs::DirBuilder::new().recursive(true).mode(0o700).create(&dir)
    };
    #[cfg(not(unix))]
    let made = std::fs::create_dir_all(&dir);
    if made.is_ok() {
        command.env("XDG_RUNTIME_DIR", dir);
    }
}
