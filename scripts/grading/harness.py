"""The grader side of the grading harness: tests and comparisons here, the student's code elsewhere.

``grade(...)`` grades submissions against an autograder zip built by ``scripts/build_assignments.py``:

* the zip is read once, checked against its recorded SHA-256, and its test files are compiled into
  this process; the reference package the tests import is this interpreter's install
  (``rotations.__file__`` is logged), never a copy from the zip or a submission;
* each (submission, question) is judged by a fork of this process (``judge``) that runs the
  question's tests; the tests receive stand-ins for the student's functions that send the inputs
  to a worker (``zygote.py``: a fresh process, another uid when run as root, resource limits, an
  audit hook) and turn its answer back into floats, integer/bool arrays, strings, tuples or SymPy
  expressions parsed by ``symparse`` (nothing else is accepted);
* after each question the worker and everything it started are killed: every process of its uid
  (root), its process group and its descendants, and orphans adopted by the zygote;
* each question gets a status: ok, crash (the exception), timeout, memory, delegation (the module),
  similarity (to the package's printed kernels), each with a note.
"""
from __future__ import annotations

import ast
import builtins
import hashlib
import importlib.util
import inspect
import io
import json
import os
import select
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import types
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import sympy as sp

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import similarity  # noqa: E402
import symparse  # noqa: E402
from symparse import NotPlainData  # noqa: E402

sys.path.remove(str(HERE))

ZYGOTE = HERE / "zygote.py"
DENY_MODULES = ("rotations", "scipy.spatial.transform")
SEVERITY = ["ok", "crash", "timeout", "memory", "delegation", "similarity"]  # the worst one names a question
MAX_MESSAGE = 64 << 20
DEFAULT_UID_BASE = 2_000_000_000  # as root: worker slot k runs as uid/gid DEFAULT_UID_BASE + k
#: Imported by the zygote before any worker forks: a worker of another uid may be unable to read the
#: interpreter's own files (a Python installed under /root), so common imports must be there already.
#: Not scipy.integrate or scipy.optimize: they import scipy.spatial, and so scipy.spatial.transform.
PRELOAD = ("numpy", "numpy.linalg", "sympy", "scipy", "scipy.linalg", "scipy.special", "math", "cmath", "itertools",
           "functools", "collections", "fractions", "decimal", "statistics", "random", "sysconfig", "importlib",
           "importlib.util", "importlib.machinery", "typing", "dataclasses", "warnings", "copy", "operator", "re",
           "textwrap", "string", "enum", "numbers", "time", "glob", "shutil", "subprocess", "zipfile", "tempfile",
           "pathlib", "inspect", "traceback", "linecache", "contextlib", "abc", "heapq", "bisect", "array", "struct",
           "pprint", "timeit", "unittest", "doctest")


# ----------------------------------------------------------------------------- the autograder zip


@dataclass
class Case:
    name: str
    fn: object
    params: list[str]
    points: float
    hidden: bool


@dataclass
class Question:
    name: str
    points: float
    cases: list[Case] = field(default_factory=list)

    @property
    def functions(self) -> list[str]:
        return list(dict.fromkeys(p for c in self.cases for p in c.params))


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def expected_hash(autograder: Path) -> str | None:
    path = autograder.with_name(autograder.name + ".sha256")
    return path.read_text().split()[0] if path.is_file() else None


_GUARD_SHIM = types.ModuleType("grading_guard")
# the tests' guard() wrapped functions that ran in the grader; here they run in a worker already
_GUARD_SHIM.guard = lambda *fns: fns[0] if len(fns) == 1 else fns
_GUARD_SHIM.ReferenceUsed = AssertionError


def _test_import(name, globals=None, locals=None, fromlist=(), level=0):
    if name == "grading_guard":
        return _GUARD_SHIM
    return builtins.__import__(name, globals, locals, fromlist, level)


def load_questions(data: bytes) -> dict[str, Question]:
    """Questions of an autograder zip, in order, with their tests compiled here (never in a worker)."""
    out = {}
    test_builtins = dict(vars(builtins), __import__=_test_import)
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        for member in sorted(n for n in z.namelist() if n.startswith("tests/") and n.endswith(".py")):
            source = z.read(member).decode()
            tree = ast.parse(source)
            # otter's decorator is replaced by one that records the cases
            tree.body = [n for n in tree.body if not (isinstance(n, ast.ImportFrom) and n.module == "otter.test_files")]
            cases = []

            def test_case(points=None, hidden=False, **_):
                def record(fn):
                    cases.append((fn, points, hidden))
                    return fn
                return record

            ns = {"__builtins__": test_builtins, "test_case": test_case, "__name__": f"tests.{Path(member).stem}"}
            exec(compile(tree, member, "exec"), ns)
            name = ns.get("name", Path(member).stem)
            points = ns.get("points", 1)
            if isinstance(points, list):
                per = [float(p) for p in points]
            else:
                per = [float(points) / max(1, len(cases))] * len(cases)
            q = Question(name, float(sum(per)))
            for (fn, p, hidden), default in zip(cases, per):
                q.cases.append(Case(fn.__name__, fn, list(inspect.signature(fn).parameters),
                                    default if p is None else float(p), bool(hidden)))
            out[name] = q
    return out


# ----------------------------------------------------------------------------- submissions


def submission_cells(path: Path, assignment: str) -> list[str]:
    """The code cells of a submission notebook (or of the notebook inside an exported zip).

    Only the notebook's code is taken from a zip: files it carries (a ``rotations`` package, tests)
    are never unpacked.
    """
    if path.suffix == ".zip":
        with zipfile.ZipFile(path) as z:
            names = [i for i in z.infolist() if i.filename.endswith(".ipynb") and "/." not in "/" + i.filename
                     and not i.filename.startswith("__MACOSX")]
            pick = [i for i in names if Path(i.filename).name == f"{assignment}.ipynb"] or names
            if not pick:
                raise ValueError("no notebook in the zip")
            if pick[0].file_size > 50 << 20:
                raise ValueError("notebook over 50 MB")
            raw = z.read(pick[0])
    else:
        if path.stat().st_size > 50 << 20:
            raise ValueError("notebook over 50 MB")
        raw = path.read_bytes()
    nb = json.loads(raw)
    cells = []
    for cell in nb.get("cells", []):
        if cell.get("cell_type") == "code":
            src = cell.get("source", "")
            cells.append("".join(src) if isinstance(src, list) else str(src))
    return cells


# ----------------------------------------------------------------------------- plain data


class NotAnswered(AssertionError):
    """The student's function is missing or returns ``...`` (the blank edition)."""


class StudentError(AssertionError):
    """The student's function raised; the test fails."""


class WorkerGone(BaseException):
    """The worker died or stopped talking; the question's remaining tests cannot run."""


class OutOfTime(BaseException):
    """The question's time is spent (the tests cannot catch it: it is not an Exception)."""


def encode_input(x, depth=0):
    """The tests' inputs as plain data for the worker."""
    if depth > 16:
        raise TypeError("input nested too deeply")
    if x is None:
        return None
    if isinstance(x, (sp.Basic, sp.MatrixBase)):
        return {"sym": sp.srepr(x)}
    if isinstance(x, str):
        return {"s": x}
    if isinstance(x, (tuple, list)):
        return {"seq": [encode_input(v, depth + 1) for v in x]}
    if type(x) in (bool, int, float):
        kind = {bool: "b", int: "i", float: "f"}[type(x)]
        return {"nd": [x], "shape": [], "kind": kind, "py": True}
    a = np.asarray(x)
    if a.dtype.kind not in "biuf":
        raise TypeError(f"the tests pass {a.dtype} data, which the harness cannot send")
    kind = "b" if a.dtype.kind == "b" else "i" if a.dtype.kind in "iu" else "f"
    return {"nd": a.ravel().tolist(), "shape": list(a.shape), "kind": kind}


def decode_answer(x, depth=0):
    """The worker's answer, checked: only what ``zygote.encode`` writes is accepted."""
    if depth > 16:
        raise NotPlainData("answer nested too deeply")
    if x is None:
        return None
    if not isinstance(x, dict):
        raise NotPlainData(f"answer is a bare {type(x).__name__}")
    keys = set(x)
    if keys == {"unanswered"}:
        raise NotAnswered("not answered (the function returns ...)")
    if keys == {"s"} and type(x["s"]) is str:
        return x["s"]
    if keys == {"seq"} and type(x["seq"]) is list:
        return tuple(decode_answer(v, depth + 1) for v in x["seq"])
    if keys == {"sym"}:
        return symparse.parse(x["sym"])
    if keys in ({"nd", "shape", "kind"}, {"nd", "shape", "kind", "py"}):
        flat, shape, kind = x["nd"], x["shape"], x["kind"]
        if (type(flat) is not list or type(shape) is not list or kind not in ("b", "i", "f") or len(shape) > 32
                or not all(type(n) is int and 0 <= n for n in shape) or int(np.prod(shape)) != len(flat)
                or len(flat) > 20_000_000):
            raise NotPlainData("malformed array answer")
        if not all(type(v) in (int, float, bool) for v in flat):
            raise NotPlainData("array answer holds non-numbers")
        if kind == "i" and any(type(v) is int and abs(v) >= 2**63 for v in flat):
            raise NotPlainData("integer answer out of range")
        a = np.array(flat, dtype=np.float64 if kind == "f" else np.int64 if kind == "i" else bool).reshape(shape)
        if x.get("py") is True:
            return {"b": bool, "i": int, "f": float}[kind](a[()])
        return a[()] if a.ndim == 0 else a
    raise NotPlainData("malformed answer")


# ----------------------------------------------------------------------------- talking to a worker


def send(sock: socket.socket, obj) -> None:
    data = json.dumps(obj).encode()
    sock.sendall(struct.pack(">I", len(data)) + data)


class Channel:
    """One worker connection: framed JSON with a deadline; events are collected on the way."""

    def __init__(self, sock: socket.socket, deadline: float):
        self.sock, self.deadline = sock, deadline
        self.buf = b""
        self.events: list[tuple[str, str]] = []
        self.cell = None

    def _read(self, n: int) -> bytes:
        while len(self.buf) < n:
            left = self.deadline - time.monotonic()
            if left <= 0:
                raise OutOfTime()
            self.sock.settimeout(left)
            try:
                chunk = self.sock.recv(1 << 20)
            except socket.timeout:
                raise OutOfTime() from None
            except OSError as e:
                raise WorkerGone(f"connection lost: {e}") from None
            if not chunk:
                raise WorkerGone("the worker died")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def message(self) -> dict:
        """The next reply; audit events and cell progress reports are recorded, not returned."""
        while True:
            (n,) = struct.unpack(">I", self._read(4))
            if n > MAX_MESSAGE:
                raise WorkerGone("message over 64 MiB")
            try:
                msg = json.loads(self._read(n))
            except (ValueError, RecursionError):
                raise WorkerGone("the worker sent something that is not JSON") from None
            if not isinstance(msg, dict):
                raise WorkerGone("the worker sent something that is not a message")
            if set(msg) == {"event", "what"} and isinstance(msg["event"], str) and isinstance(msg["what"], str):
                event = (msg["event"][:20], msg["what"][:300])
                # a flood of refusals must not fill the grader's memory; a delegation is always kept
                if len(self.events) < 1000 or event[0] == "delegation" and event not in self.events:
                    self.events.append(event)
                continue
            if set(msg) == {"cell"}:
                self.cell = msg["cell"]
                continue
            return msg

    def send(self, obj) -> None:
        try:
            send(self.sock, obj)
        except OSError as e:
            raise WorkerGone(f"connection lost: {e}") from None


class StudentFunction:
    """Stands in for one of the student's functions in the tests: a call is a message to the worker."""

    def __init__(self, name: str, channel: Channel, defined: bool, outcome: dict):
        self.__name__ = self.name = name
        self.channel, self.defined, self.outcome = channel, defined, outcome

    def __call__(self, *args, **kwargs):
        if not self.defined:
            raise NotAnswered(f"{self.name} is not defined")
        self.channel.send({"op": "call", "fn": self.name, "args": [encode_input(a) for a in args],
                           "kwargs": {k: encode_input(v) for k, v in kwargs.items()}, "err": np.geterr()})
        reply = self.channel.message()
        if "error" in reply:
            kind, message = str(reply.get("error"))[:100], str(reply.get("message"))[:300]
            if kind == "MemoryError":
                self.outcome.setdefault("memory", f"{self.name}: MemoryError")
            else:
                self.outcome.setdefault("crash", f"{self.name}: {kind}: {message}")
            raise StudentError(f"{self.name} raised {kind}: {message}")
        if set(reply) != {"ok"}:
            raise WorkerGone("malformed reply")
        try:
            return decode_answer(reply["ok"])
        except NotPlainData as e:
            self.outcome.setdefault("crash", f"{self.name}: {e}")
            raise StudentError(str(e)) from None


# ----------------------------------------------------------------------------- the sandbox


@dataclass
class Sandbox:
    """Where workers come from: the zygote, its socket, the scratch root, the identities and limits."""

    root: Path
    zygote: subprocess.Popen
    socket_path: str
    as_root: bool
    uid_base: int
    limits: dict
    rotations_file: str
    stdlib_readable: bool = True
    lock: int | None = None

    def identity(self, slot: int) -> tuple[int, int]:
        if self.as_root:
            return self.uid_base + slot, self.uid_base + slot
        return os.getuid(), os.getgid()

    def describe(self) -> str:
        if self.as_root:
            stdlib = "" if self.stdlib_readable else (
                "; the interpreter's files are not readable by those uids: only the modules in "
                "harness.PRELOAD and the virtual environment's can be imported")
            return (f"workers run as uid/gid {self.uid_base}+slot, no groups; limits {self.limits}; "
                    f"reference {self.rotations_file}{stdlib}")
        return (f"NOT ROOT: workers run as the grader's own uid {os.getuid()} (no privilege separation: only "
                f"the audit hook and the limits stand between them and the grader's files); limits {self.limits}; "
                f"reference {self.rotations_file}")

    def close(self) -> None:
        try:
            os.killpg(self.zygote.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.zygote.wait()
        shutil.rmtree(self.root, ignore_errors=True)
        if self.lock is not None:
            os.close(self.lock)  # releases the uid range


def _read_dirs() -> list[str]:
    import site
    dirs = {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix, *site.getsitepackages()}
    return sorted(d for d in dirs if d and d != "/")


def _deny_dirs(rotations_file: str) -> list[str]:
    dirs = [str(Path(rotations_file).resolve().parent)]
    spec = importlib.util.find_spec("scipy")
    if spec and spec.origin:
        dirs.append(str(Path(spec.origin).resolve().parent / "spatial" / "transform"))
    return dirs


def start_sandbox(memory_mb: int = 2048, cpu_s: int = 60, nproc: int = 32, fsize_mb: int = 16,
                  uid_base: int = DEFAULT_UID_BASE) -> Sandbox:
    import rotations

    rotations_file = str(Path(rotations.__file__).resolve())
    root = Path(tempfile.mkdtemp(prefix="grade-sandbox-"))
    os.chmod(root, 0o711)  # workers may enter their own scratch below, not list or create here
    private = root / "zygote"
    private.mkdir(mode=0o700)
    socket_path = str(private / "sock")
    as_root = os.geteuid() == 0
    lock = None
    if as_root:
        # two grading runs on one uid range would kill each other's workers (kill by uid)
        for k in range(64):
            lock = _try_lock(uid_base)
            if lock is not None:
                break
            uid_base += 1000
        else:
            raise RuntimeError("no free worker uid range (another 64 grading runs hold them?)")
    if not as_root:
        # RLIMIT_NPROC counts every process of the uid: the grader's own user already runs some
        mine = sum(1 for p in Path("/proc").glob("[0-9]*") if _owner(p) == os.getuid())
        nproc = mine + nproc
    config = {"socket": socket_path, "deny_dirs": _deny_dirs(rotations_file), "read_dirs": _read_dirs(),
              "deny_modules": list(DENY_MODULES), "preload": list(PRELOAD)}
    env = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
           "MKL_NUM_THREADS": "1", "HOME": str(private)}
    zygote = subprocess.Popen([sys.executable, "-I", str(ZYGOTE), json.dumps(config)], stdin=subprocess.DEVNULL,
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env, cwd=str(private),
                              start_new_session=True, close_fds=True)
    line = zygote.stdout.readline()
    if line.strip() != b"ready":
        zygote.kill()
        raise RuntimeError(f"the grading zygote did not start: {line.decode(errors='replace').strip()}")
    limits = {"memory_mb": memory_mb, "cpu_s": cpu_s, "nproc": nproc, "fsize_mb": fsize_mb}
    return Sandbox(root, zygote, socket_path, as_root, uid_base, limits, rotations_file,
                   _world_readable(Path(os.__file__).parent), lock)


def _try_lock(uid_base: int) -> int | None:
    import fcntl

    path = Path(tempfile.gettempdir()) / f"rotations-grading-uids-{uid_base}.lock"
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o600)
    except OSError:
        return None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        return None
    return fd


def _world_readable(path: Path) -> bool:
    """Whether another uid can read ``path`` (every folder above it searchable by others)."""
    path = path.resolve()
    if not path.stat().st_mode & 0o004:
        return False
    return all(p.stat().st_mode & 0o001 for p in [path, *path.parents])


def _owner(proc: Path) -> int | None:
    try:
        for line in (proc / "status").read_text().splitlines():
            if line.startswith("Uid:"):
                return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        return None
    return None


def _stat(pid: int) -> tuple[int, str] | None:
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return int(fields[1]), fields[0]
    except (OSError, ValueError, IndexError):
        return None


def _live_uid(uid: int) -> list[int]:
    out = []
    for p in Path("/proc").glob("[0-9]*"):
        if _owner(p) == uid:
            st = _stat(int(p.name))
            if st and st[1] != "Z":
                out.append(int(p.name))
    return out


def _descendants(pid: int) -> list[int]:
    children: dict[int, list[int]] = {}
    for p in Path("/proc").glob("[0-9]*"):
        st = _stat(int(p.name))
        if st:
            children.setdefault(st[0], []).append(int(p.name))
    out, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            out.append(child)
            todo.append(child)
    return out


def kill_worker(sandbox: Sandbox, slot: int, worker_pid: int | None) -> int:
    """Kill the worker and everything it started; return how many processes survived (0)."""
    if worker_pid:
        for p in _descendants(worker_pid):
            try:
                os.kill(p, signal.SIGKILL)
            except ProcessLookupError:
                pass
        for target in (lambda: os.killpg(worker_pid, signal.SIGKILL), lambda: os.kill(worker_pid, signal.SIGKILL)):
            try:
                target()
            except (ProcessLookupError, PermissionError):
                pass
    if not sandbox.as_root:
        time.sleep(0.05)
        return sum(1 for _ in _descendants(worker_pid)) if worker_pid else 0
    uid, gid = sandbox.identity(slot)
    for _ in range(200):
        if not _live_uid(uid):
            return 0
        # kill(-1) from a process of that uid reaches every process of that uid, whatever its session
        pid = os.fork()
        if pid == 0:
            try:
                os.setgroups([])
                os.setgid(gid)
                os.setuid(uid)
                os.kill(-1, signal.SIGKILL)
            except BaseException:
                pass
            os._exit(0)
        os.waitpid(pid, 0)
        time.sleep(0.01)
    return len(_live_uid(uid))


# ----------------------------------------------------------------------------- one question


def judge(question: Question, cells: list[str], sandbox: Sandbox, slot: int, scratch: Path,
          timeout: float, report) -> dict:
    """Run one question's tests against one submission (in a fork of the grader). Never raises."""
    start = time.monotonic()
    deadline = start + timeout
    outcome: dict[str, str] = {}
    result = {"score": 0.0, "status": "ok", "note": "", "events": [], "cell_errors": [], "failures": []}
    uid, gid = sandbox.identity(slot)
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    channel = Channel(sock, deadline)
    score = 0.0
    try:
        sock.connect(sandbox.socket_path)
        send(sock, {"scratch": str(scratch), "uid": uid, "gid": gid,
                    "limits": dict(sandbox.limits, cpu_s=int(timeout) + 1)})
        hello = channel.message()
        report({"worker": int(hello["pid"])})
        channel.send({"op": "load", "cells": cells, "names": question.functions})
        loaded = channel.message()
        channel.cell = None  # from here on a death is in a call, not in a cell
        result["cell_errors"] = [str(e)[:300] for e in loaded.get("errors", [])][:20]
        defined = {n: loaded.get("loaded", {}).get(n) is True for n in question.functions}
        proxies = {n: StudentFunction(n, channel, defined[n], outcome) for n in question.functions}
        for case in question.cases:
            try:
                with np.errstate(all="warn"):
                    case.fn(*[proxies[p] for p in case.params])
                score += case.points
            except (OutOfTime, WorkerGone):
                raise
            except NotAnswered as e:
                outcome.setdefault("unanswered", str(e))
                result["failures"].append(f"{case.name}: {e}")
            except Exception as e:  # a failed assertion, or the tests choking on a wrong answer
                result["failures"].append(f"{case.name}: {type(e).__name__}: {str(e)[:200]}")
    except OutOfTime:
        where = f" while running code cell {channel.cell + 1}" if channel.cell is not None else ""
        outcome["timeout"] = f"killed after {timeout:g} s{where}"
    except WorkerGone as e:
        cell = f" while running code cell {channel.cell + 1}" if channel.cell is not None else ""
        outcome.setdefault("crash", f"worker: {e}{cell}")
    except Exception as e:  # the harness itself
        outcome["crash"] = f"grader: {type(e).__name__}: {e}"
    finally:
        sock.close()
    result["events"] = channel.events
    delegated = [what for kind, what in channel.events if kind == "delegation"]
    if delegated:
        outcome["delegation"] = ", ".join(sorted(set(delegated)))[:300]
    if any(e.split(":")[1].strip() == "MemoryError" for e in result["cell_errors"] if e.count(":") >= 1):
        outcome.setdefault("memory", "MemoryError in a cell")
    status = max((k for k in outcome if k in SEVERITY), key=SEVERITY.index, default="ok")
    result["status"] = status
    if status in ("delegation", "similarity"):
        score = 0.0
    result["score"] = score
    notes = [f"{k}: {v}" for k, v in outcome.items() if k != "ok"]
    if result["failures"] and status == "ok" and "unanswered" not in outcome:
        notes.append(result["failures"][0])
    result["note"] = " ".join("; ".join(notes).split())[:400]  # one line in the CSV
    result["seconds"] = time.monotonic() - start
    return result


# ----------------------------------------------------------------------------- many submissions


@dataclass
class Task:
    student: str
    question: Question
    cells: list[str] | None
    flagged: str | None = None  # similarity note, when the question is not run
    error: str | None = None  # the submission could not be read


def grade(students: dict[str, Path], questions: dict[str, Question], assignment: str, *, timeout: float = 60.0,
          jobs: int = 1, threshold: float = similarity.THRESHOLD, memory_mb: int = 2048,
          uid_base: int = DEFAULT_UID_BASE, log=None, separately: bool = False) -> dict[str, dict[str, dict]]:
    """student -> question -> result. Each question of each student in its own judge and worker.

    ``separately``: one student at a time (all of a student's questions finish before the next
    student's start), to compare with a batch.
    """
    log = log or (lambda student, text: None)
    import rotations

    rotations.set_num_threads(1)  # no thread pool in the grader: judges are forks of it
    kernels = similarity.cached_kernels(Path(rotations.__file__).resolve().parent / "generated")
    _warm_up(questions)
    tasks = []
    for student, path in students.items():
        try:
            cells = submission_cells(path, assignment)
        except Exception as e:
            for q in questions.values():
                tasks.append(Task(student, q, None, error=f"unreadable submission: {type(e).__name__}: {e}"))
            continue
        source = "\n\n".join(similarity.strip_magics(c) for c in cells)
        for q in questions.values():
            hit = similarity.flag(source, q.functions, kernels, threshold)
            tasks.append(Task(student, q, cells, flagged=hit))
    results: dict[str, dict[str, dict]] = {s: {} for s in students}
    sandbox = start_sandbox(memory_mb=memory_mb, cpu_s=int(timeout) + 1, uid_base=uid_base)
    try:
        for student in students:
            log(student, f"sandbox: {sandbox.describe()}")
        if separately:
            for student in students:
                _run([t for t in tasks if t.student == student], sandbox, timeout, max(1, jobs), results, log)
        else:
            _run(tasks, sandbox, timeout, max(1, jobs), results, log)
    finally:
        sandbox.close()
    return results


def _warm_up(questions: dict[str, Question]) -> None:
    """Load the reference kernels the tests call once here, so that each judge (a fork) has them."""
    import rotations

    class Reference:
        def __init__(self, name):
            self.fn = getattr(rotations, name, None)

        def __call__(self, *a, **k):
            if self.fn is None:
                raise NotAnswered("no reference")
            return self.fn(*a, **k)

    devnull = open(os.devnull, "w")
    old = sys.stdout
    sys.stdout = devnull
    try:
        for q in questions.values():
            for case in q.cases:
                try:
                    with np.errstate(all="ignore"):
                        case.fn(*[Reference(p) for p in case.params])
                except Exception:
                    pass
    finally:
        sys.stdout = old
        devnull.close()


def _run(tasks: list[Task], sandbox: Sandbox, timeout: float, jobs: int, results, log) -> None:
    pending = list(tasks)
    running: dict[int, dict] = {}
    free = list(range(jobs))
    while pending or running:
        while pending and free:
            task = pending.pop(0)
            if task.error or task.flagged:
                status = "crash" if task.error else "similarity"
                results[task.student][task.question.name] = {
                    "score": 0.0, "status": status, "note": task.error or task.flagged, "seconds": 0.0,
                    "events": [], "cell_errors": [], "failures": []}
                continue
            slot = free.pop(0)
            uid, gid = sandbox.identity(slot)
            scratch = sandbox.root / f"slot{slot}-{len(pending)}-{time.monotonic_ns()}"
            scratch.mkdir(mode=0o700)
            if sandbox.as_root:
                os.chown(scratch, uid, gid)
            r, w = os.pipe()
            sys.stdout.flush()
            sys.stderr.flush()
            pid = os.fork()
            if pid == 0:
                os.close(r)
                try:
                    def report(obj):
                        os.write(w, (json.dumps(obj) + "\n").encode())
                    out = judge(task.question, task.cells, sandbox, slot, scratch, timeout, report)
                    report({"result": out})
                except BaseException as e:
                    try:
                        report({"result": {"score": 0.0, "status": "crash", "note": f"grader: {e!r}"[:300],
                                           "seconds": 0.0, "events": [], "cell_errors": [], "failures": []}})
                    except BaseException:
                        pass
                os._exit(0)
            os.close(w)
            running[pid] = {"task": task, "slot": slot, "fd": r, "buf": b"", "start": time.monotonic(),
                            "scratch": scratch, "worker": None, "result": None}
        if not running:
            continue
        fds = {info["fd"]: pid for pid, info in running.items()}
        ready, _, _ = select.select(list(fds), [], [], 0.2)
        for fd in ready:
            info = running[fds[fd]]
            chunk = os.read(fd, 1 << 20)
            if chunk:
                info["buf"] += chunk
                continue
            _finish(fds[fd], running, sandbox, results, log, killed=False, free=free)
        now = time.monotonic()
        for pid, info in list(running.items()):
            if now - info["start"] > timeout + 30:  # the judge itself hangs (a comparison that never ends)
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                _finish(pid, running, sandbox, results, log, killed=True, free=free)


def _finish(pid, running, sandbox, results, log, killed, free) -> None:
    info = running.pop(pid)
    os.waitpid(pid, 0)
    os.close(info["fd"])
    result, worker = None, None
    for line in info["buf"].decode(errors="replace").splitlines():
        try:
            msg = json.loads(line)
        except ValueError:
            continue
        worker = msg.get("worker", worker)
        result = msg.get("result", result)
    survivors = kill_worker(sandbox, info["slot"], worker)
    shutil.rmtree(info["scratch"], ignore_errors=True)
    if result is None:
        result = {"score": 0.0, "status": "timeout" if killed else "crash",
                  "note": "the comparison ran past the time limit" if killed else "the grader's judge died",
                  "seconds": time.monotonic() - info["start"], "events": [], "cell_errors": [], "failures": []}
    result["survivors"] = survivors
    if survivors:
        result["note"] = (result["note"] + f"; {survivors} processes survived").lstrip("; ")
    task = info["task"]
    results[task.student][task.question.name] = result
    lines = [f"{task.question.name}: {result['score']:g}/{task.question.points:g} {result['status']}"
             f" ({result['seconds']:.1f} s) {result['note']}"]
    lines += [f"  cell error: {e}" for e in result.get("cell_errors", [])]
    counts: dict[tuple, int] = {}
    for k, w in result.get("events", []):
        counts[k, w] = counts.get((k, w), 0) + 1
    lines += [f"  audit: {k} {w}" + (f" (x{n})" if n > 1 else "") for (k, w), n in counts.items()]
    lines += [f"  failed: {f}" for f in result.get("failures", [])]
    log(task.student, "\n".join(lines))
    free.append(info["slot"])
    free.sort()
