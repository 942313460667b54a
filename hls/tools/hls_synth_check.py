#!/usr/bin/env python3
"""hls_synth_check.py - fail when HLS kernel code leaves the synthesizable C++ subset.

Vitis HLS turns C++ functions into hardware, so everything must be known at compile
time: the size of every memory, the depth of every call chain, the target of every call.
Its synthesizable subset therefore excludes dynamic memory (new/delete, malloc/free),
recursion, virtual functions and other calls through pointers, exceptions, RTTI, and the
standard-library containers (which allocate, throw, or both).  This script checks one or
more translation units of the kernel against those rules.  The compiler is the judge
wherever possible: each source is compiled with

    <cxx> -std=c++20 -fno-exceptions -fno-rtti -O0 -g -fcallgraph-info=su
          -fdump-tree-gimple-lineno -H -Wno-unknown-pragmas -c  (plus -I/-D/--isystem)

(and preprocessed once more with `-E -dI`), and only its output is inspected: the
diagnostics, the `-H` header tree, the `-dI` include directives, the symbols of the object
(`nm`), the call graph (`.ci`, VCG format) and the GIMPLE dump.  Requires GCC >= 10
(for -fcallgraph-info) and binutils `nm`; Python 3 standard library only.

Rules (the name in the first column is what the report and --expect use):

  exceptions     `throw`/`try`/`catch` do not compile under -fno-exceptions; the compiler's
                 "exception handling disabled" error is reported.  The object is also
                 scanned for the exception runtime: __cxa_allocate_exception, __cxa_throw,
                 __cxa_begin_catch, __gxx_personality_v0, _Unwind_Resume, ... and the
                 libstdc++ throw helpers std::__throw_* that containers call.
                 Why: hardware has no stack unwinding.
  rtti           `typeid` and `dynamic_cast` do not compile under -fno-rtti; the compiler's
                 error is reported.  The object is also scanned for typeinfo (_ZTI*), typeinfo
                 names (_ZTS*), __dynamic_cast, __cxa_bad_cast/__cxa_bad_typeid.
                 Why: run-time type information needs vtables and a runtime library.
  heap           Object references operator new/new[]/delete/delete[] (_Znw*, _Zna*, _Zdl*,
                 _Zda*, any overload except placement new/delete, which allocate
                 nothing; an operator delete called only from deleting destructors
                 "D0", which every class with a virtual destructor has in its vtable, is
                 left to the virtual rule), malloc/calloc/realloc/free/aligned_alloc/
                 posix_memalign/memalign/valloc/pvalloc/strdup, or __cxa_vec_new/delete.
                 Why: hardware memories have a size fixed at synthesis time.
  virtual        Object holds or references a vtable/VTT/construction vtable/thunk (_ZTV*,
                 _ZTT*, _ZTC*, _ZTh*, _ZTv*, _ZTc*) or __cxa_pure_virtual; or the GIMPLE dump
                 shows a virtual dispatch (OBJ_TYPE_REF).  A call through a base pointer whose
                 vtable lives in another TU leaves no vtable symbol, which is why the GIMPLE
                 dump is checked as well.  Why: no virtual functions in the HLS subset.
  indirect-call  The call graph has an edge to GCC's "__indirect_call" placeholder that is
                 not a virtual dispatch: a call through a function pointer.  Why: every call
                 must resolve to one hardware block at synthesis time.
  recursion      The call graph (all checked TUs merged) has a cycle: a function that calls
                 itself (direct recursion) or a ring of functions (mutual recursion).  At -O0
                 nothing is inlined, so each template instantiation is its own node and
                 compile-time template recursion (f<N> calls f<N-1>) is correctly NOT a cycle.
                 Why: call depth must be bounded at synthesis time.
  dynamic-stack  The call graph's stack-usage annotation (-fcallgraph-info=su) says a
                 function's frame is "(dynamic)": a variable-length array or alloca().
                 "(dynamic,bounded)" is not counted: at -O0 on x86-64 it only means that
                 the function pushes stack-passed arguments (calls with > 6 arguments).
                 Why: like the heap, a memory whose size is unknown at synthesis time.
  stl-header     A forbidden C++ standard-library header is included directly by a checked
                 source or by one of its project headers (headers outside the compiler's
                 system directories and --isystem dirs).  Headers pulled in by allowed
                 system headers are NOT counted: <math.h> in C++ mode includes <cmath>, which
                 includes <bits/stl_algobase.h> and <new>; that is fine.  The header tree
                 comes from -H; directives skipped by include guards (so absent from -H,
                 e.g. <new> after <cmath> already pulled it in) come from `-E -dI`, so the
                 check sees exactly the #include lines the preprocessor kept (#if 0 blocks
                 do not count).  Forbidden:
                   containers/views: array vector deque forward_list list map set
                     unordered_map unordered_set stack queue flat_map flat_set bitset valarray
                     span mdspan string string_view hash_map hash_set
                   allocation/ownership: new memory memory_resource scoped_allocator any
                     functional coroutine
                   exceptions/RTTI: exception stdexcept system_error typeinfo typeindex
                     stacktrace cxxabi.h
                   I/O, text, locale: iostream istream ostream ios iosfwd iomanip sstream
                     fstream streambuf strstream syncstream spanstream print format locale
                     codecvt regex filesystem
                   concurrency: thread mutex shared_mutex condition_variable future atomic
                     stdatomic.h semaphore latch barrier stop_token execution
                   libstdc++/libc++ implementation headers (bits/..., ext/..., backward/...,
                     tr1/..., __*/...), which would bypass the list above.
                 std::array is rejected too: it is a fixed-size aggregate that HLS could map
                 to a memory, but the project rule is "no STL containers"; use a C array.
                 Allowed: every C header (stdint.h, stddef.h, math.h, stdlib.h, ... also in
                 their C++ spelling cstdint, cmath, ...) and the allocation-free utility
                 headers (type_traits, limits, utility, algorithm, numeric, bit, concepts,
                 cassert, tuple, optional, complex, ...): what they are used for is judged
                 by the object-level rules.
  cxx-runtime    Other C++ runtime support with no hardware meaning: function-local statics
                 with dynamic initialisation (__cxa_guard_*, _ZGV guard variables),
                 static destructors (__cxa_atexit), thread_local (_ZTH/_ZTW), global
                 constructors (_GLOBAL__sub_I_*), other __cxa_*/__gxx_* symbols.
  compile-error  The source does not compile for another reason (syntax error, missing
                 header).  It is reported, never taken for one of the rules above.

When the strict compile fails only with exceptions/RTTI errors, the source is compiled
again with -fexceptions -frtti, and that object is used for the heap, virtual,
indirect-call, recursion, dynamic-stack and cxx-runtime rules (the exceptions/RTTI symbols
such a build necessarily contains are ignored), so one bad construct does not hide others.

Output: one line per violation, "RULE: what [symbol/header/function] at FILE[:LINE]",
then a summary.  Exit status: 0 clean, 1 at least one violation, 2 usage or tool error
(compiler missing, source missing, compiler wrote no call graph, ...).  With --expect
RULE (repeatable), exit 0 only if the set of rules that fired is exactly the expected set:
test cases use it so a bad example failing for an unrelated reason does not count.

Known limits: only what the compiler emits for the checked TUs is seen, so a virtual
function that is declared but neither dispatched nor given a vtable here passes; recursion
through a function defined in a TU that is not checked is not seen; the header rule judges
include directives, not uses (a forbidden type reached through an allowed system header
is judged by the object-level rules); `delete` through a pointer to a class with a virtual
destructor goes through the vtable's deleting destructor, so it is reported as virtual, not
heap.  Standard-library code instantiated in the kernel is checked like kernel code, e.g.
std::sort (allowed header <algorithm>) is reported as recursion (std::__introsort_loop),
which is what Vitis HLS would reject as well.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field

PROG = "hls_synth_check"

RULES = {
    "exceptions": "throw/try/catch or exception runtime",
    "rtti": "typeid/dynamic_cast or typeinfo",
    "heap": "dynamic memory (new/delete, malloc/free)",
    "virtual": "virtual functions (vtables, virtual dispatch)",
    "indirect-call": "call through a function pointer",
    "recursion": "direct or mutual recursion in the call graph",
    "dynamic-stack": "variable-length array or alloca",
    "stl-header": "forbidden C++ standard-library header",
    "cxx-runtime": "other C++ runtime support (guarded statics, static ctors/dtors)",
    "compile-error": "source does not compile for another reason",
}

# ----------------------------------------------------------------------------- headers
_HEADER_GROUPS = {
    "STL container/view": "array vector deque forward_list list map set unordered_map "
                          "unordered_set stack queue flat_map flat_set bitset valarray "
                          "span mdspan string string_view hash_map hash_set",
    "allocation/ownership": "new memory memory_resource scoped_allocator any functional "
                            "coroutine",
    "exceptions/RTTI": "exception stdexcept system_error typeinfo typeindex stacktrace "
                       "cxxabi.h",
    "I/O/text/locale": "iostream istream ostream ios iosfwd iomanip sstream fstream "
                       "streambuf strstream syncstream spanstream print format locale "
                       "codecvt regex filesystem",
    "concurrency": "thread mutex shared_mutex condition_variable future atomic stdatomic.h "
                   "semaphore latch barrier stop_token execution",
}
FORBIDDEN_HEADERS = {h: group for group, names in _HEADER_GROUPS.items() for h in names.split()}
_INTERNAL_DIRS = {"bits", "ext", "debug", "backward", "tr1", "tr2", "pstl", "parallel",
                  "profile", "decimal"}


def classify_std_header(name):
    """Why the standard-library header `name` (as spelled after the library dir) is
    forbidden, or None if it is allowed."""
    name = name.replace("\\", "/").lstrip("/")
    if name in FORBIDDEN_HEADERS:
        return FORBIDDEN_HEADERS[name]
    parts = name.split("/")
    if len(parts) > 1 and parts[0] == "experimental":
        return FORBIDDEN_HEADERS.get(parts[-1])
    if parts[0] in _INTERNAL_DIRS or parts[0].startswith("__"):
        return "standard-library implementation header"
    return None  # C headers (.h and c*), utility headers


# ----------------------------------------------------------------------------- symbols
_C_HEAP = {"malloc", "calloc", "realloc", "reallocarray", "free", "aligned_alloc",
           "posix_memalign", "memalign", "valloc", "pvalloc", "strdup", "strndup"}
_EXC_RUNTIME = {"__cxa_allocate_exception", "__cxa_free_exception", "__cxa_throw",
                "__cxa_rethrow", "__cxa_begin_catch", "__cxa_end_catch",
                "__cxa_get_exception_ptr", "__cxa_current_exception_type",
                "__cxa_call_unexpected", "__cxa_call_terminate", "__cxa_end_cleanup",
                "__cxa_init_primary_exception", "__cxa_allocate_dependent_exception",
                "__cxa_free_dependent_exception", "__gxx_personality_v0",
                "__gxx_personality_sj0", "_Unwind_Resume", "_Unwind_RaiseException"}
_RTTI_RUNTIME = {"__dynamic_cast", "__cxa_bad_cast", "__cxa_bad_typeid"}
_VIRT_RUNTIME = {"__cxa_pure_virtual", "__cxa_deleted_virtual"}
_PLACEMENT = {"_ZnwmPv", "_ZnamPv", "_ZdlPvS_", "_ZdaPvS_",   # LP64
              "_ZnwjPv", "_ZnajPv"}                          # ILP32
_STD_THROW = re.compile(r"^_ZSt\d+__throw_")


def classify_symbol(m):
    """(rule, what) for a mangled symbol name, or None."""
    if m.startswith("_ZTVN10__cxxabiv1"):
        return "rtti", "type_info class vtable"
    if m in _PLACEMENT:
        return None  # placement new/delete construct in place; they allocate nothing
    if m.startswith(("_Znw", "_Zna")):
        return "heap", "operator new"
    if m.startswith(("_Zdl", "_Zda")):
        return "heap", "operator delete"
    if m in _C_HEAP:
        return "heap", "C heap function"
    if m.startswith(("__cxa_vec_new", "__cxa_vec_delete")):
        return "heap", "array new/delete runtime"
    if m in _EXC_RUNTIME:
        return "exceptions", "exception runtime"
    if _STD_THROW.match(m):
        return "exceptions", "libstdc++ throw helper"
    if m.startswith("_ZTI"):
        return "rtti", "typeinfo"
    if m.startswith("_ZTS"):
        return "rtti", "typeinfo name"
    if m in _RTTI_RUNTIME:
        return "rtti", "RTTI runtime"
    if m.startswith("_ZTV"):
        return "virtual", "vtable"
    if m.startswith("_ZTT"):
        return "virtual", "VTT (virtual bases)"
    if m.startswith("_ZTC"):
        return "virtual", "construction vtable"
    if m.startswith(("_ZTh", "_ZTv", "_ZTc")):
        return "virtual", "virtual thunk"
    if m in _VIRT_RUNTIME:
        return "virtual", "pure/deleted virtual stub"
    if m.startswith("_ZGV"):
        return "cxx-runtime", "guard variable of a dynamically initialised static"
    if m.startswith(("_ZTH", "_ZTW")):
        return "cxx-runtime", "thread_local support"
    if m.startswith("_GLOBAL__sub_I_"):
        return "cxx-runtime", "dynamic initialisation of globals"
    if m.startswith(("__cxa_", "__gxx_")):
        return "cxx-runtime", "C++ runtime support"
    return None


# ----------------------------------------------------------------------------- plumbing
class ToolError(Exception):
    pass


@dataclass(frozen=True)
class Violation:
    rule: str
    what: str
    where: str

    def line(self):
        return f"{self.rule}: {self.what} at {self.where}"


@dataclass
class Graph:
    labels: dict = field(default_factory=dict)    # title -> label lines
    defined: set = field(default_factory=set)     # titles with a body in some TU
    edges: dict = field(default_factory=dict)     # title -> {callee title: call location}


def run(cmd, verbose, **kw):
    if verbose:
        print("+ " + " ".join(cmd), file=sys.stderr)
    env = dict(os.environ, LC_ALL="C", LANG="C")
    env.pop("GCC_COLORS", None)
    try:
        return subprocess.run(cmd, capture_output=True, text=True, errors="replace",
                              env=env, **kw)
    except FileNotFoundError as exc:
        raise ToolError(f"cannot run {cmd[0]}: {exc}") from exc


def system_include_dirs(cxx, std, verbose):
    """The compiler's own #include <...> search list (no user flags)."""
    res = run([cxx, f"-std={std}", "-x", "c++", "-E", "-v", "-"], verbose, input="")
    dirs, inside = [], False
    for line in res.stderr.splitlines():
        if line.startswith("#include <...> search starts here"):
            inside = True
        elif line.startswith("End of search list"):
            break
        elif inside and line.startswith(" "):
            dirs.append(os.path.realpath(line.strip().split(" (")[0]))
    if res.returncode != 0 or not dirs:
        raise ToolError(f"cannot read the include search list of {cxx}:\n{res.stderr}")
    return dirs


def is_cxx_library_dir(d):
    return any(os.path.isfile(os.path.join(d, f))
               for f in ("cstddef", "bits/c++config.h", "__config"))


def under(path, d):
    return path == d or path.startswith(d.rstrip("/") + "/")


class Checker:
    def __init__(self, args):
        self.a = args
        self.std = args.std
        sysdirs = system_include_dirs(args.cxx, args.std, args.verbose)
        self.system_dirs = sysdirs + [os.path.realpath(d) for d in args.isystem]
        self.cxx_dirs = [d for d in sysdirs if is_cxx_library_dir(d)]
        self.violations = []   # ordered, de-duplicated
        self._seen = set()
        self.notes = []
        self.graph = Graph()
        self.virtual_locs = {}  # "file:line:col" -> function signature

    # -- helpers
    def add(self, rule, what, where):
        v = Violation(rule, what, where)
        if v not in self._seen:
            self._seen.add(v)
            self.violations.append(v)

    def is_system(self, path):
        rp = os.path.realpath(path)
        return any(under(rp, d) for d in self.system_dirs)

    def std_name(self, path):
        """Name of `path` relative to the C++ library dir that holds it (shortest name),
        or None if it is not a C++ standard-library file."""
        rp = os.path.realpath(path)
        names = [os.path.relpath(rp, d) for d in self.cxx_dirs if under(rp, d)]
        return min(names, key=len) if names else None

    def flags(self):
        f = [f"-std={self.std}", "-Wno-unknown-pragmas"]
        f += [f"-I{d}" for d in self.a.include]
        for d in self.a.isystem:
            f += ["-isystem", d]
        f += [f"-D{d}" for d in self.a.define]
        return f

    def resolve_project(self, spelled, quoted, includer):
        dirs = ([os.path.dirname(includer)] if quoted else []) + list(self.a.include)
        for d in dirs:
            p = os.path.join(d, spelled)
            if os.path.isfile(p) and not self.is_system(p):
                return p
        return None

    # -- one translation unit
    def check(self, src):
        if not os.path.isfile(src):
            raise ToolError(f"no such source file: {src}")
        if self.a.keep_temps:
            tmp = tempfile.mkdtemp(prefix="hls_synth_check.")
            self.notes.append(f"temporary files of {src} kept in {tmp}")
            self._check(src, tmp)
        else:
            with tempfile.TemporaryDirectory(prefix="hls_synth_check.") as tmp:
                self._check(src, tmp)

    def compile(self, src, outdir, extra, header_tree):
        os.makedirs(outdir, exist_ok=True)
        obj = os.path.join(outdir, "tu.o")
        cmd = [self.a.cxx] + self.flags() + extra + [
            "-O0", "-g", "-fcallgraph-info=su", "-fdump-tree-gimple-lineno",
            "-fdiagnostics-color=never", "-fno-diagnostics-show-caret"]
        if header_tree:
            cmd.append("-H")
        cmd += ["-x", "c++", "-c", src, "-o", obj]
        return run(cmd, self.a.verbose), obj

    def _check(self, src, tmp):
        dirs = self.preprocess(src, tmp)
        res, obj = self.compile(src, os.path.join(tmp, "strict"),
                                ["-fno-exceptions", "-fno-rtti"], header_tree=True)
        self.header_tree(src, res.stderr, dirs)

        errors, tool_errors = [], []
        for line in res.stderr.splitlines():
            m = re.match(r"^(.+?):(\d+):(\d+): (?:fatal )?error: (.*)$", line)
            if m:
                errors.append((f"{m[1]}:{m[2]}", m[4]))
            elif re.match(r"^[^.\s][^:]*: (?:fatal )?error: ", line):
                tool_errors.append(line)
        if res.returncode != 0 and not errors:
            raise ToolError(f"{self.a.cxx} failed on {src}:\n" +
                            ("\n".join(tool_errors) or res.stderr.strip()))
        other = False
        for where, msg in errors:
            if "exception handling disabled" in msg:
                self.add("exceptions", f"compiler: {msg}", where)
            elif "-fno-rtti" in msg:
                self.add("rtti", f"compiler: {msg}", where)
            else:
                other = True
                self.add("compile-error", f"compiler: {msg}", where)

        skip = set()
        if res.returncode != 0:
            if other:
                self.notes.append(f"{src}: does not compile; object-level rules skipped")
                return
            res, obj = self.compile(src, os.path.join(tmp, "fallback"),
                                    ["-fexceptions", "-frtti"], header_tree=False)
            if res.returncode != 0:
                self.notes.append(f"{src}: does not compile with -fexceptions -frtti "
                                  "either; object-level rules skipped")
                return
            skip = {"exceptions", "rtti"}
        outdir = os.path.dirname(obj)
        ci = os.path.splitext(obj)[0] + ".ci"
        if not os.path.isfile(ci):
            raise ToolError(f"{self.a.cxx} wrote no call graph ({ci}); GCC >= 10 is needed")
        self.gimple(outdir)
        callers = self.callgraph(ci)
        self.symbols(src, obj, skip, callers)

    # -- headers, part 1: `-E -dI` (directives, incl. those skipped by include guards)
    def preprocess(self, src, tmp):
        """Returns {(includer, resolved path): line} and records violations for include
        directives in project files whose target the preprocessor did not open again."""
        out = os.path.join(tmp, "pp.ii")
        res = run([self.a.cxx] + self.flags() + ["-x", "c++", "-E", "-dI", src, "-o", out],
                  self.a.verbose)
        entered = {}
        if res.returncode != 0 or not os.path.isfile(out):
            return entered  # the compile step reports the error
        marker = re.compile(r'^# (\d+) "((?:[^"\\]|\\.)*)"((?: \d+)*)\s*$')
        directive = re.compile(r"^#\s*(include|include_next|import)\b\s*(.*)$")
        cur, cur_sys, lineno = None, True, 0
        pending = None  # (includer, line, spelled text)
        skipped = []
        with open(out, encoding="utf-8", errors="replace") as fh:
            for raw in fh:
                text = raw.rstrip("\n")
                m = marker.match(text)
                if m:
                    flags = m[3].split()
                    cur, lineno = os.path.normpath(m[2]), int(m[1])
                    cur_sys = "3" in flags or cur.startswith("<")
                    if pending and "1" in flags:
                        entered[(pending[0], cur)] = pending[1]
                        pending = None
                    continue
                if not text.strip():
                    lineno += 1
                    continue
                if pending:  # no file was entered: skipped by an include guard
                    skipped.append(pending)
                    pending = None
                d = directive.match(text)
                if d and cur and not cur_sys:
                    pending = (cur, lineno, d[2].strip())
                lineno += 1
        if pending:
            skipped.append(pending)
        for includer, line, spelled in skipped:
            m = re.match(r'^([<"])([^>"]+)[>"]', spelled)
            if not m:
                continue  # computed include; its first opening is in the -H tree
            name = m[2]
            if self.resolve_project(name, m[1] == '"', includer):
                continue
            why = classify_std_header(name)
            if why:
                self.add("stl-header", f"#include <{name}> ({why})", f"{includer}:{line}")
        return entered

    # -- headers, part 2: the -H tree of the strict compile
    def header_tree(self, src, stderr, entered):
        stack = [os.path.normpath(src)]
        for line in stderr.splitlines():
            m = re.match(r"^(\.+) (.+)$", line)
            if not m:
                continue
            depth, path = len(m[1]), os.path.normpath(m[2])
            if depth > len(stack):  # malformed; resynchronise
                depth = len(stack)
            del stack[depth:]
            parent = stack[-1]
            stack.append(path)
            if self.is_system(parent) or not self.is_system(path):
                continue  # only headers a project file includes itself; project headers ok
            name = self.std_name(path)
            if name is None:
                continue  # C library or third-party system header
            why = classify_std_header(name)
            if why:
                line_no = entered.get((parent, path))
                where = f"{parent}:{line_no}" if line_no else parent
                self.add("stl-header", f"#include <{name}> ({why}; {path})", where)

    # -- object symbols
    def symbols(self, src, obj, skip, callers):
        nm = self.a.nm
        raw = run([nm, "-p", "-l", obj], self.a.verbose)
        dem = run([nm, "-p", "-l", "-C", obj], self.a.verbose)
        if raw.returncode != 0:
            raise ToolError(f"{nm} failed on {obj}:\n{raw.stderr}")
        rows = raw.stdout.splitlines()
        drows = dem.stdout.splitlines() if dem.returncode == 0 else []
        if len(drows) != len(rows):
            drows = rows
        pat = re.compile(r"^[0-9A-Fa-f]*\s+(\S)\s(.+)$")
        for r, d in zip(rows, drows):
            m, md = pat.match(r), pat.match(d)
            if not m:
                continue
            name, _, loc = m[2].partition("\t")
            hit = classify_symbol(name.strip())
            if not hit or hit[0] in skip:
                continue
            if hit[0] == "heap" and name.startswith(("_Zdl", "_Zda")):
                cs = callers.get(name.strip(), set())
                if cs and all(c.rsplit(":", 1)[-1].endswith("D0Ev") for c in cs):
                    continue  # only a vtable's deleting destructor: the virtual rule's find
            dname = md[2].partition("\t")[0].strip() if md else name
            if len(dname) > 160:
                dname = dname[:150] + " ..."
            shown = dname if dname == name or len(name) > 60 else f"{dname} [{name}]"
            kind = "uses" if m[1] in "Uw" else "defines"
            self.add(hit[0], f"{kind} {shown} ({hit[1]})", loc.strip() or src)

    # -- GIMPLE: virtual dispatch sites
    def gimple(self, outdir):
        for fn in sorted(os.listdir(outdir)):
            if not fn.endswith(".gimple"):
                continue
            func = "?"
            with open(os.path.join(outdir, fn), encoding="utf-8", errors="replace") as fh:
                for line in fh:
                    if line[:1] not in ("", " ", "\t", "\n", "{", "}", "[", ";"):
                        func = line.strip()
                    if "OBJ_TYPE_REF(" in line:
                        m = re.search(r"\[([^\]\s]+):(\d+):(\d+)", line)
                        loc = f"{os.path.normpath(m[1])}:{m[2]}:{m[3]}" if m else "?"
                        self.virtual_locs.setdefault(loc, func)

    # -- call graph
    def callgraph(self, ci):
        s = r'"((?:[^"\\]|\\.)*)"'
        node = re.compile(r"^node: \{ title: " + s + " label: " + s + r"(.*)\}\s*$")
        edge = re.compile(r"^edge: \{ sourcename: " + s + " targetname: " + s +
                          " label: " + s)
        g = self.graph
        local_indirect = []
        callers = {}  # callee title -> caller titles, this TU only
        with open(ci, encoding="utf-8", errors="replace") as fh:
            for line in fh:
                m = node.match(line)
                if m:
                    title, label = m[1], m[2].split("\\n")
                    ext = "ellipse" in m[3]
                    if not ext or title not in g.labels:
                        g.labels[title] = label
                    if not ext:
                        g.defined.add(title)
                        # "(dynamic)" = VLA/alloca; "(dynamic,bounded)" is only the
                        # pushes of stack-passed call arguments at -O0: not counted.
                        if len(label) > 2 and re.search(r"\(dynamic\)", label[2]):
                            self.add("dynamic-stack",
                                     f"{label[0]} has a variable-size frame ({label[2]})",
                                     label[1])
                    continue
                m = edge.match(line)
                if m:
                    src, dst, loc = m[1], m[2], m[3]
                    callers.setdefault(dst, set()).add(src)
                    if dst == "__indirect_call":
                        local_indirect.append((src, loc))
                    else:
                        g.edges.setdefault(src, {}).setdefault(dst, loc)
        for src, loc in local_indirect:
            fname = g.labels.get(src, [src])[0]
            key = self._norm_loc(loc)
            if key in self.virtual_locs:
                self.virtual_locs[key] = None  # reported here
                self.add("virtual", f"virtual call in {fname}", loc)
            else:
                self.add("indirect-call", f"call through a function pointer in {fname}", loc)
        for loc, func in list(self.virtual_locs.items()):
            if func is not None:
                self.add("virtual", f"virtual call in {func}", loc)
                self.virtual_locs[loc] = None
        return callers

    @staticmethod
    def _short(name):
        """Drops the "[with T = ...]" tail of very long template instantiation names."""
        if len(name) > 120 and " [with " in name:
            return name.split(" [with ")[0] + " [with ...]"
        return name

    @staticmethod
    def _norm_loc(loc):
        m = re.match(r"^(.+):(\d+):(\d+)$", loc)
        return f"{os.path.normpath(m[1])}:{m[2]}:{m[3]}" if m else loc

    def recursion(self):
        g = self.graph
        nodes = sorted(set(g.edges) | {d for e in g.edges.values() for d in e})
        index, low, on, stack, sccs, counter = {}, {}, set(), [], [], [0]
        for root in nodes:  # iterative Tarjan
            if root in index:
                continue
            work = [(root, iter(sorted(g.edges.get(root, {}))))]
            index[root] = low[root] = counter[0]
            counter[0] += 1
            stack.append(root)
            on.add(root)
            while work:
                v, it = work[-1]
                advanced = False
                for w in it:
                    if w not in index:
                        index[w] = low[w] = counter[0]
                        counter[0] += 1
                        stack.append(w)
                        on.add(w)
                        work.append((w, iter(sorted(g.edges.get(w, {})))))
                        advanced = True
                        break
                    if w in on:
                        low[v] = min(low[v], index[w])
                if advanced:
                    continue
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    sccs.append(comp)
        for comp in sccs:
            if len(comp) == 1 and comp[0] not in g.edges.get(comp[0], {}):
                continue
            cycle = self._cycle(sorted(comp), set(comp))
            names = [self._short(g.labels.get(t, [t])[0]) for t in cycle]
            start = g.labels.get(cycle[0], ["", "?"])
            where = start[1] if len(start) > 1 else "?"
            kind = "direct" if len(comp) == 1 else "mutual"
            self.add("recursion", f"{kind} recursion: " + " -> ".join(names + names[:1]),
                     where)

    def _cycle(self, comp, members):
        """One cycle through comp[0] inside the strongly connected component."""
        g, start = self.graph, comp[0]
        prev, frontier, seen = {}, [start], {start}
        while frontier:
            nxt = []
            for v in frontier:
                for w in sorted(g.edges.get(v, {})):
                    if w == start:
                        path = [v]
                        while path[-1] != start:
                            path.append(prev[path[-1]])
                        return list(reversed(path))
                    if w in members and w not in seen:
                        seen.add(w)
                        prev[w] = v
                        nxt.append(w)
            frontier = nxt
        return [start]


def main(argv=None):
    epilog = "rules:\n" + "\n".join(f"  {k:<14} {v}" for k, v in RULES.items()) + \
        "\n\nexit status: 0 clean (or --expect met), 1 violation (or --expect not met), " \
        "2 usage/tool error.\nSee the docstring at the top of this file for what each rule " \
        "checks and why."
    p = argparse.ArgumentParser(
        prog="hls_synth_check.py",
        description="Check that HLS kernel translation units stay inside the Vitis HLS "
                    "synthesizable C++ subset (no heap, exceptions, RTTI, recursion, virtual "
                    "calls, STL containers), using g++'s own diagnostics, -H header tree, "
                    "object symbols and -fcallgraph-info call graph.",
        epilog=epilog, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("sources", nargs="+", metavar="SOURCE", help="translation units to check")
    p.add_argument("--cxx", default=os.environ.get("CXX", "g++"),
                   help="C++ compiler, GCC >= 10 (default: $CXX or g++)")
    p.add_argument("-I", dest="include", action="append", default=[], metavar="DIR",
                   help="project include dir (its headers are checked), repeatable")
    p.add_argument("--isystem", action="append", default=[], metavar="DIR",
                   help="third-party include dir treated as system (its headers' own "
                        "includes are not checked), repeatable")
    p.add_argument("-D", dest="define", action="append", default=[], metavar="NAME[=VAL]",
                   help="preprocessor define, repeatable")
    p.add_argument("--std", default="c++20", help="language standard (default: c++20)")
    p.add_argument("--nm", default="nm", help="nm program (default: nm)")
    p.add_argument("--expect", action="append", default=[], metavar="RULE",
                   choices=sorted(RULES),
                   help="exit 0 only if exactly these rules fire (repeatable); for tests "
                        "of bad examples")
    p.add_argument("--keep-temps", action="store_true", help="keep the compiler outputs")
    p.add_argument("-v", "--verbose", action="store_true", help="print the commands run")
    a = p.parse_args(argv)
    if shutil.which(a.cxx) is None:
        print(f"{PROG}: error: compiler not found: {a.cxx}", file=sys.stderr)
        return 2
    try:
        chk = Checker(a)
        for src in a.sources:
            chk.check(src)
        chk.recursion()
    except ToolError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return 2

    for v in chk.violations:
        print(v.line())
    for n in chk.notes:
        print(f"{PROG}: note: {n}")
    fired = sorted({v.rule for v in chk.violations})
    files = ", ".join(a.sources)
    if chk.violations:
        print(f"{PROG}: {len(chk.violations)} violation(s) of rule(s) {', '.join(fired)} "
              f"in {files}")
    else:
        print(f"{PROG}: OK, {files} stays in the synthesizable subset")
    if a.expect:
        want = sorted(set(a.expect))
        if fired == want:
            print(f"{PROG}: expectation met: exactly {', '.join(want)} fired")
            return 0
        print(f"{PROG}: expectation NOT met: expected {', '.join(want)}, "
              f"fired {', '.join(fired) or 'nothing'}")
        return 1
    return 1 if chk.violations else 0


if __name__ == "__main__":
    sys.exit(main())
