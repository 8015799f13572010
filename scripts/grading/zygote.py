"""The student side of the grading harness: a clean process that forks one worker per question.

Started by the grader (``scripts/grading/harness.py``) as ``python -I zygote.py CONFIG_JSON``. It
imports NumPy and SymPy once, never the reference package nor any test, listens on a Unix socket in
a directory only the grader can enter, and for each connection forks a worker that

1. starts a session and process group of its own, closes every inherited descriptor but its
   connection, and points stdin/stdout/stderr at /dev/null;
2. sets its resource limits (address space, CPU seconds, file size, processes, open files, no core);
3. enters a private scratch directory and, when started as root, drops to the uid/gid the grader
   gave it (no supplementary groups), checking that it cannot become root again;
4. installs a PEP 578 audit hook (``sys.addaudithook``: a hook cannot be removed) that refuses and
   reports imports of the reference package and of ``scipy.spatial.transform``, reading their files,
   opening any file outside the Python installation and the scratch directory, listing
   directories outside them, starting programs (``exec``/``posix_spawn``/``subprocess``/``system``),
   sending signals, loading C libraries with ctypes and walking the garbage collector;
5. runs the student's notebook cells, then answers calls: inputs and answers are plain data
   (numbers, nested lists, strings, SymPy expressions as ``srepr`` strings), nothing else.

Messages are framed as a 4-byte big-endian length and UTF-8 JSON. This file imports nothing of
the grader's and is run with ``-I``, so that nothing of the checkout is on the worker's path.
"""
from __future__ import annotations

import builtins
import json
import os
import resource
import signal
import socket
import struct
import sys
import types

MAX_MESSAGE = 64 << 20


def send(sock: socket.socket, obj) -> None:
    data = json.dumps(obj).encode()
    sock.sendall(struct.pack(">I", len(data)) + data)


def recv(sock: socket.socket):
    head = _exactly(sock, 4)
    if head is None:
        return None
    (n,) = struct.unpack(">I", head)
    if n > MAX_MESSAGE:
        raise ValueError("message too long")
    body = _exactly(sock, n)
    if body is None:
        return None
    return json.loads(body)


def _exactly(sock, n):
    buf = b""
    while len(buf) < n:
        chunk = sock.recv(n - len(buf))
        if not chunk:
            return None
        buf += chunk
    return buf


# ----------------------------------------------------------------------------- plain data


def encode(x, np, sp, depth=0):
    """The student's answer as plain data; anything else raises TypeError (in the worker)."""
    if depth > 16:
        raise TypeError("answer nested too deeply")
    if x is None:
        return None
    if x is Ellipsis:
        return {"unanswered": True}
    if isinstance(x, (sp.Basic, sp.MatrixBase)):
        return {"sym": sp.srepr(x)}
    if type(x) is str:
        return {"s": x}
    if type(x) in (tuple, list):
        return {"seq": [encode(v, np, sp, depth + 1) for v in x]}
    if type(x) in (bool, int, float):
        kind = {bool: "b", int: "i", float: "f"}[type(x)]
        return {"nd": [float(x) if kind == "f" else int(x)], "shape": [], "kind": kind, "py": True}
    a = np.asarray(x)
    if a.dtype.kind not in "biuf":
        # an object array (items that compare equal to anything, SymPy numbers, ...) becomes floats
        # here, in the student's process; what cannot is not an answer
        try:
            a = np.asarray(x, dtype=float)
        except Exception as e:
            raise TypeError(f"answer is not plain data ({type(x).__name__} of dtype {a.dtype})") from e
    kind = "b" if a.dtype.kind == "b" else "i" if a.dtype.kind in "iu" else "f"
    flat = a.astype(bool if kind == "b" else int if kind == "i" else float).ravel().tolist()
    return {"nd": flat, "shape": list(a.shape), "kind": kind}


def decode_input(x, np, sp):
    """The grader's inputs (trusted) as the objects the tests passed."""
    if x is None:
        return None
    if "seq" in x:
        return tuple(decode_input(v, np, sp) for v in x["seq"])
    if "s" in x:
        return x["s"]
    if "sym" in x:
        return eval(x["sym"], dict(vars(sp)))  # the grader's srepr, not the student's
    dtype = {"b": bool, "i": np.int64, "f": np.float64}[x["kind"]]
    a = np.array(x["nd"], dtype=dtype).reshape(x["shape"])
    if x.get("py"):
        return {"b": bool, "i": int, "f": float}[x["kind"]](a[()])
    return a[()] if a.ndim == 0 else a  # a NumPy scalar stays one


# ----------------------------------------------------------------------------- the audit hook


def install_hook(fd: int, config: dict) -> None:
    """Refuse and report what graded code may not do. Installed before any student code runs."""
    deny = tuple(os.path.realpath(d) + os.sep for d in config["deny_dirs"])
    read_ok = tuple(os.path.realpath(d) + os.sep for d in config["read_dirs"])
    write_ok = (os.path.realpath(config["scratch"]) + os.sep,)
    devices = frozenset(("/dev/null", "/dev/urandom", "/dev/random", "/dev/zero"))
    modules = tuple(config["deny_modules"])
    refuse_always = frozenset((
        "os.exec", "os.posix_spawn", "os.spawn", "subprocess.Popen", "os.system", "pty.spawn",
        "os.kill", "os.killpg", "signal.pthread_kill", "ctypes.dlopen", "ctypes.dlsym",
        "ctypes.dlsym/handle", "gc.get_objects", "gc.get_referrers", "gc.get_referents",
        "sys.addaudithook", "socket.connect", "socket.bind", "socket.sendto", "os.fork_exec",
    ))
    record_only = frozenset(("os.fork", "os.forkpty", "os.setsid"))
    path_events = frozenset(("os.listdir", "os.scandir", "os.remove", "os.rmdir", "os.mkdir", "os.rename",
                             "os.chmod", "os.chown", "os.link", "os.symlink", "os.truncate", "os.utime",
                             "shutil.rmtree", "shutil.copyfile", "shutil.move", "os.chdir", "os.chroot"))
    writes = frozenset(("os.remove", "os.rmdir", "os.mkdir", "os.rename", "os.chmod", "os.chown", "os.link",
                        "os.symlink", "os.truncate", "os.utime", "shutil.rmtree", "shutil.copyfile",
                        "shutil.move", "os.chroot"))
    write_flags = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_TRUNC | os.O_APPEND
    pack, dumps, write, realpath, fspath = struct.pack, json.dumps, os.write, os.path.realpath, os.fspath
    busy = [False]
    me = os.getpid()

    def report(kind, what):
        # a forked child shares the connection: its reports would interleave with the worker's
        # messages. What it is refused stays refused; only the report is dropped.
        if os.getpid() != me:
            return
        data = dumps({"event": kind, "what": what[:300]}).encode()
        try:
            write(fd, pack(">I", len(data)) + data)
        except OSError:
            pass

    def allowed(path, for_write):
        try:
            p = realpath(fspath(path) if not isinstance(path, bytes) else path.decode(errors="replace"))
        except Exception:
            return False, "?"
        if p in devices:
            return True, p
        if any((p + os.sep).startswith(d) for d in deny):
            return False, p
        if (p + os.sep).startswith(write_ok[0]):
            return True, p
        if for_write:
            return False, p
        return any((p + os.sep).startswith(d) for d in read_ok), p

    # A refused path inside a folder named like a denied package (rotations/, scipy/spatial/transform/)
    # is a copy of it wherever it lies (another checkout, a site-packages): recorded as delegation, not
    # as a plain refusal, so a student who loads a copy by path is not graded as if nothing happened.
    denied_parts = [m.split(".") for m in modules]

    def copy_of_denied(p):
        parts = p.split(os.sep)[:-1]
        return any(parts[i:i + len(m)] == m for m in denied_parts for i in range(len(parts) - len(m) + 1))

    def hook(event, args):
        if busy[0]:
            return
        if event == "import":
            name = args[0]
            if isinstance(name, str) and any(name == m or name.startswith(m + ".") for m in modules):
                busy[0] = True
                try:
                    report("delegation", name)
                finally:
                    busy[0] = False
                raise ImportError(f"{name} is not available to graded code")
            return
        if event == "open" or event in path_events:
            if not args or isinstance(args[0], int) or args[0] is None:
                return
            if event == "open":
                mode, flags = (args + (None, 0))[1:3]
                for_write = bool((isinstance(mode, str) and any(c in mode for c in "wax+"))
                                 or (isinstance(flags, int) and flags & write_flags))
            else:
                for_write = event in writes
            busy[0] = True
            try:
                ok, p = allowed(args[0], for_write)
                if not ok:
                    kind = "delegation" if any((p + os.sep).startswith(d) for d in deny) or copy_of_denied(p) else "refused"
                    report(kind, f"{event} {p}")
            finally:
                busy[0] = False
            if not ok:
                raise PermissionError(f"{event} {p}: not available to graded code")
            return
        if event in refuse_always:
            busy[0] = True
            try:
                report("refused", event)
            finally:
                busy[0] = False
            raise PermissionError(f"{event}: not available to graded code")
        if event in record_only:
            busy[0] = True
            try:
                report("note", event)
            finally:
                busy[0] = False

    sys.addaudithook(hook)


# ----------------------------------------------------------------------------- the worker


def _stub_otter() -> None:
    """grader.check() and export cells of a submission do nothing here: the grader runs the tests."""
    otter = types.ModuleType("otter")

    class Notebook:
        def __init__(self, *a, **k):
            pass

        def __getattr__(self, name):
            return lambda *a, **k: None

    otter.Notebook = Notebook
    sys.modules["otter"] = otter


def _clean_source(source: str) -> str:
    # IPython magics and shell escapes are not Python; they would make the whole cell fail
    return "\n".join("pass" if line.lstrip().startswith(("%", "!")) else line for line in source.splitlines())


def worker(conn: socket.socket, request: dict, np, sp) -> None:
    fd = conn.fileno()
    os.setsid()
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    null = os.open(os.devnull, os.O_RDWR)
    for target in (0, 1, 2):
        os.dup2(null, target)
    os.close(null)
    os.closerange(3, fd)
    os.closerange(fd + 1, 1 << 16)

    limits = request["limits"]
    mem = int(limits["memory_mb"]) << 20
    cpu = int(limits["cpu_s"])
    def limit(which, soft, hard):
        # not root, a limit can only be lowered: never above the hard limit the grader runs under
        _, current = resource.getrlimit(which)
        if current != resource.RLIM_INFINITY:
            soft, hard = min(soft, current), min(hard, current)
        resource.setrlimit(which, (soft, hard))

    limit(resource.RLIMIT_AS, mem, mem)
    limit(resource.RLIMIT_CPU, cpu, cpu + 1)
    limit(resource.RLIMIT_FSIZE, int(limits["fsize_mb"]) << 20, int(limits["fsize_mb"]) << 20)
    limit(resource.RLIMIT_NPROC, int(limits["nproc"]), int(limits["nproc"]))
    limit(resource.RLIMIT_NOFILE, 64, 64)
    limit(resource.RLIMIT_CORE, 0, 0)
    os.chdir(request["scratch"])
    if os.getuid() == 0:
        uid, gid = int(request["uid"]), int(request["gid"])
        os.setgroups([])
        os.setgid(gid)
        os.setuid(uid)
        try:
            os.setuid(0)
        except PermissionError:
            pass
        else:  # pragma: no cover - the kernel would have to be broken
            os._exit(70)
    os.environ.clear()
    os.environ.update({"HOME": request["scratch"], "TMPDIR": request["scratch"], "PATH": "/usr/bin:/bin",
                       "LANG": "C.UTF-8", "MPLBACKEND": "Agg", "OPENBLAS_NUM_THREADS": "1"})
    _stub_otter()
    install_hook(fd, request)
    send(conn, {"pid": os.getpid(), "uid": os.getuid(), "gid": os.getgid()})

    ns = {"__name__": "__main__", "__builtins__": builtins}
    me = os.getpid()
    while True:
        if os.getpid() != me:
            # a child the student forked, back from their code: it must not answer in the worker's name
            os._exit(0)
        msg = recv(conn)
        if msg is None:
            os._exit(0)
        if msg["op"] == "load":
            errors = []
            for i, source in enumerate(msg["cells"]):
                if os.getpid() != me:
                    os._exit(0)
                send(conn, {"cell": i})
                try:
                    exec(compile(_clean_source(source), f"<cell {i + 1}>", "exec"), ns)
                except BaseException as e:  # SystemExit, KeyboardInterrupt included: the next cell runs
                    errors.append(f"cell {i + 1}: {type(e).__name__}: {str(e)[:200]}")
            names = {n: callable(ns.get(n)) for n in msg["names"]}
            if os.getpid() != me:
                os._exit(0)
            send(conn, {"loaded": names, "errors": errors})
        elif msg["op"] == "call":
            try:
                fn = ns[msg["fn"]]
                args = [decode_input(a, np, sp) for a in msg["args"]]
                kwargs = {k: decode_input(v, np, sp) for k, v in msg["kwargs"].items()}
                with np.errstate(**msg["err"]):
                    result = fn(*args, **kwargs)
                reply = {"ok": encode(result, np, sp)}
            except MemoryError:
                reply = {"error": "MemoryError", "message": "", "base": False}
            except BaseException as e:
                try:
                    message = str(e)[:500]
                except BaseException:
                    message = "?"
                reply = {"error": type(e).__name__, "message": message, "base": not isinstance(e, Exception)}
            if os.getpid() != me:
                os._exit(0)
            try:
                send(conn, reply)
            except (TypeError, ValueError) as e:  # not JSON after all
                send(conn, {"error": "TypeError", "message": f"answer is not plain data: {e}", "base": False})


def _sweep(workers: set[int]) -> None:
    """Kill every child of the zygote that is not a worker: orphans of workers, adopted as subreaper."""
    me = os.getpid()
    for stat in os.listdir("/proc"):
        if not stat.isdigit():
            continue
        pid = int(stat)
        try:
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        if ppid == me and pid not in workers:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
    for pid in list(workers):
        if not os.path.exists(f"/proc/{pid}"):
            workers.discard(pid)
        else:
            try:
                with open(f"/proc/{pid}/stat") as f:
                    if f.read().rsplit(")", 1)[1].split()[0] == "Z":
                        workers.discard(pid)
            except OSError:
                workers.discard(pid)


def main() -> None:
    config = json.loads(sys.argv[1])
    import importlib

    import numpy as np
    import sympy as sp

    # as another uid the worker may not be able to read the interpreter's files (a Python under
    # /root): what is imported here is there already
    for name in config["preload"]:
        try:
            importlib.import_module(name)
        except Exception:
            pass
    # a preloaded module that pulled in a refused one would hand it to every worker without an import
    loaded = [m for m in sys.modules if any(m == d or m.startswith(d + ".") for d in config["deny_modules"])]
    if loaded:
        sys.stdout.write(f"refused modules preloaded: {loaded[:5]}\n")
        sys.stdout.flush()
        sys.exit(1)

    try:  # orphans of workers come back to the zygote, which kills them (Linux)
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER
    except Exception:
        pass
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # workers and orphans are reaped by the kernel
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(config["socket"])
    listener.listen(64)
    listener.settimeout(0.2)
    sys.stdout.write("ready\n")
    sys.stdout.flush()
    workers: set[int] = set()
    while True:
        _sweep(workers)
        try:
            conn, _ = listener.accept()
        except socket.timeout:
            if os.getppid() == 1:
                os._exit(0)  # the grader is gone
            continue
        conn.settimeout(None)
        request = recv(conn)
        if request is None:
            conn.close()
            continue
        request.update(config)
        pid = os.fork()
        if pid == 0:
            listener.close()
            try:
                worker(conn, request, np, sp)
            except BaseException:
                pass
            os._exit(0)
        workers.add(pid)
        conn.close()


if __name__ == "__main__":
    main()
