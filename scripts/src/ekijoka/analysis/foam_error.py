"""One line for a failed run: our own error line if the solver printed one, else
OpenFOAM's FatalError / FatalIOError banner or LIGGGHTS's ERROR condensed to
`ekijoka: error: <file>: <key>: <problem>; fix: <fix>`.

OpenFOAM's banner already names the file, the entry and the line, and lists the valid
choices, but over 20-80 lines; the runner (`runEkijoka` in scripts/caseFunctions)
prints this line after the log's tail so the cause is the last thing a user sees."""
import difflib
import re
from pathlib import Path

BANNER = re.compile(r"^(?:\[\d+\] )?--> FOAM FATAL (IO )?ERROR:\s*$")
FILE_LINE = re.compile(r"^(?:\[\d+\] )?file: (\S+?)(?: at line (\d+))?\.?\s*$")


def _relative(path: str, case: Path | None) -> str:
    if case is not None:
        try:
            return str(Path(path).resolve().relative_to(Path(case).resolve()))
        except ValueError:
            pass
    return path


def _split_entry(spec: str):
    """'/case/system/fvSchemes.divSchemes.div(phi,alpha)' -> (file, 'divSchemes.div(phi,alpha)')."""
    head, _, tail = spec.rpartition("/")
    name, dot, key = tail.partition(".")
    return (head + "/" + name if head else name), (key if dot else "")


def _valid_words(lines):
    """The list after 'Valid ... :' (count, '(', words, ')')."""
    words, inside = [], False
    for line in lines:
        s = line.strip()
        if s == "(":
            inside = True
        elif s == ")" and inside:
            break
        elif inside and s:
            words.append(s)
    return words


def _openfoam(lines, start, case):
    body = []
    for line in lines[start + 1:]:
        line = re.sub(r"^\[\d+\] ?", "", line)
        if line.startswith("    From function") or line.startswith("FOAM exiting") \
                or line.startswith("FOAM aborting") or line.startswith("FOAM parallel run exiting"):
            break
        body.append(line)
    text = [l for l in body if l.strip()]
    problem = text[0].strip() if text else "OpenFOAM stopped"
    file, key, lineno = "", "", None
    for line in body:
        m = FILE_LINE.match(line)
        if m:
            file, key = _split_entry(m.group(1))
            lineno = m.group(2)
    m = re.search(r'cannot find file "([^"]+)"', problem)
    if m:
        file = m.group(1)
    m = re.search(r'"([^"]+decomposeParDict)" specifies (\d+) processors but job was started with (\d+)', problem)
    fix = "see the solver's log for the whole message"
    if m:
        file = m.group(1)
        key = "numberOfSubdomains"
        fix = (f"run decomposePar again with numberOfSubdomains {m.group(3)} "
               f"(or start the job with mpirun -np {m.group(2)})")
    elif re.search(r"Wrong token type - expected (\w+)", problem):
        kind = re.search(r"Wrong token type - expected (\w+)", problem).group(1)
        fix = f"give a {kind} value there"
    elif "cannot find file" in problem:
        fix = "create it (initial fields go in the start time's folder, e.g. 0/)"
    elif "attempt to run parallel on 1 processor" in problem:
        fix = "drop -parallel, or start with mpirun -np N where N is numberOfSubdomains"
    elif re.search(r"^Unknown .*? (?:type|scheme|model)? ?(\S+)$", problem) or "Valid" in " ".join(text):
        valid = _valid_words(body)
        bad = problem.split()[-1]
        close = difflib.get_close_matches(bad, valid, n=3)
        if valid:
            fix = (f"did you mean {' or '.join(close)}? " if close else "") + \
                f"use one of the {len(valid)} valid names listed in the log"
    elif "inconsistent dimensions" in problem.lower() or "dimensions" in problem.lower():
        fix = "give the entry in SI units with the dimensions OpenFOAM expects (see the log)"
    where = _relative(file, case) if file else "OpenFOAM"
    if lineno:
        key = f"{key} (line {lineno})" if key else f"line {lineno}"
    return f"ekijoka: error: {where}: {key + ': ' if key else ''}{problem}; fix: {fix}"


def _liggghts(lines, i, case):
    problem = re.sub(r"^ERROR(?: on proc \d+)?: ", "", lines[i].strip())
    problem = re.sub(r"\s*\([^()]*\.cpp:\d+\)$", "", problem)
    deck_line = ""
    log = Path(case) / "log.liggghts" if case is not None else None
    if log is not None and log.is_file():
        before = [l for l in log.read_text(errors="replace").splitlines() if l.strip()]
        for j in range(len(before) - 1, -1, -1):
            if before[j].startswith("ERROR"):
                deck_line = before[j - 1].strip() if j > 0 else ""
                break
    key = f"'{deck_line}'" if deck_line else "LIGGGHTS"
    return (f"ekijoka: error: LIGGGHTS deck: {key}: {problem}; fix: correct that command "
            "(LIGGGHTS's own message; log.liggghts has the deck as read)")


def condense(text: str, case=None):
    """The one line for a failed run's output (None if there is no error in it)."""
    lines = text.splitlines()
    ours = [l for l in lines if l.startswith("ekijoka: error:")]
    if ours:
        return ours[0]
    for i, line in enumerate(lines):
        if BANNER.match(line):
            return _openfoam(lines, i, case)
    for i, line in enumerate(lines):
        if line.startswith("ERROR: ") or line.startswith("ERROR on proc"):
            return _liggghts(lines, i, case)
    return None
