#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Fails when an #include breaks the layering of docs/ARCHITECTURE.md:
#   model <- io, analysis <- retrieval <- commands <- document <- project <- library <- ui <- app
# (io and analysis know only model; retrieval knows model and analysis; the commands know
# the take they edit only as EditableTake, and the document, which creates them, knows them;
# project knows the document; library knows the project; i18n stands alone; nothing in core
# includes ui or app; ui includes core and ui only),
# when a ui family includes a family it must not (UI_ALLOWED below), when a quoted include
# names no file of the repository (nor a header the build generates), and when files of core
# include each other in a circle: headers that include each other, or files of two folders
# that do (a header and its source count as one: a.cpp including b.h while b.cpp includes
# a.h is such a circle).
# Prints every offending include as file:line: and exits 1 when there is one.
set -e
cd "$(dirname "$0")/.."
exec python3 - "$@" <<'PYEOF'
import os, re, sys

# What each core folder may include besides itself ('' = core's top level: build info).
ALLOWED = {
    'model': {'model', ''},
    'io': {'model', 'io', ''},
    'analysis': {'model', 'analysis', ''},
    'retrieval': {'model', 'analysis', 'retrieval', ''},
    'document': {'model', 'io', 'analysis', 'retrieval', 'document', 'commands', 'i18n', ''},
    'commands': {'model', 'io', 'analysis', 'retrieval', 'commands', 'i18n', ''},
    'project': {'model', 'io', 'analysis', 'retrieval', 'document', 'commands', 'project', 'i18n', ''},
    'library': {'model', 'io', 'analysis', 'retrieval', 'document', 'commands', 'project', 'library', 'i18n', ''},
    'i18n': {'i18n', ''},
    '': {''},
}
# What each ui family may include besides itself and core ('' = ui's top level: theme, icons,
# palette, language menu). The widgets of one concern stand alone; clips and review compose the
# chart and the player; the window composes everything.
UI_BASE = {''}
UI_ALLOWED = {
    '': UI_BASE,
    'chart': UI_BASE,
    'playback': UI_BASE,
    'skeleton': UI_BASE,
    'panels': UI_BASE,
    'groundtruth': UI_BASE,
    'library': UI_BASE,
    'proposals': UI_BASE,
    'similarity': UI_BASE,
    'clips': UI_BASE | {'chart', 'playback'},
    'review': UI_BASE | {'chart', 'playback'},
}
# Headers the build writes (CMake's configure_file, moc, uic) rather than the repository holds.
GENERATED = re.compile(r'(^mocapcut_version\.h$|\.moc$|^moc_.*\.cpp$|^ui_.*\.h$)')
# Where a quoted include is looked up after the including file's folder (the build's include
# directories: core and ui for everything, tests/common for the tests).
SEARCH = {'core': ('core',), 'ui': ('core', 'ui'), 'app': ('core', 'ui'), 'tests': ('core', 'ui', 'tests/common')}
include = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')
problems = []
# The includes between files of core: file -> {file it includes: 'file:line'}.
core_includes = {}


def layer_of(path):
    """(top, folder): ('core', 'io'), ('ui', 'chart'), ('app', '') ... for a repository path."""
    parts = path.split('/')
    if parts[0] in ('core', 'ui'):
        return parts[0], parts[1] if len(parts) > 2 else ''
    return parts[0], ''


def resolve(src, name, top):
    """The repository path an include names, or None."""
    candidates = [os.path.join(os.path.dirname(src), name)] + [os.path.join(root, name) for root in SEARCH[top]]
    for candidate in candidates:
        if os.path.isfile(candidate):
            return os.path.normpath(candidate)
    return None


def allowed(kind, folder, tkind, tfolder):
    if kind == 'core':
        return tkind == 'core' and tfolder in ALLOWED.get(folder, set())
    if kind == 'ui':
        if tkind == 'core':
            return True
        return tkind == 'ui' and (folder == 'window' or tfolder == folder or tfolder in UI_ALLOWED.get(folder, UI_BASE))
    return True


for top in ('core', 'ui', 'app', 'tests'):
    for dirpath, _, files in os.walk(top):
        for f in sorted(files):
            if not f.endswith(('.h', '.cpp', '.in')):
                continue
            src = os.path.join(dirpath, f)
            kind, folder = layer_of(src)
            if kind == 'core' and folder not in ALLOWED:
                problems.append(f'{src}:1: core/{folder} has no row in check-layers.sh\'s ALLOWED table')
            if kind == 'ui' and folder not in UI_ALLOWED and folder != 'window':
                problems.append(f'{src}:1: ui/{folder} has no row in check-layers.sh\'s UI_ALLOWED table')
            with open(src, encoding='utf-8') as fh:
                for lineno, line in enumerate(fh, 1):
                    m = include.match(line)
                    if not m:
                        continue
                    quoted, name = m.group(1) == '"', m.group(2)
                    target = resolve(src, name, top)
                    if target is None:
                        # <...> is a system, Qt, Eigen, Assimp or OpenSSL header; "..." must be ours.
                        if quoted and not GENERATED.search(name):
                            problems.append(f'{src}:{lineno}: "{name}" is no file of the repository')
                        continue
                    tkind, tfolder = layer_of(target)
                    if not allowed(kind, folder, tkind, tfolder):
                        problems.append(f'{src}:{lineno}: {kind}/{folder} must not include {target}')
                    if kind == 'core' and tkind == 'core':
                        core_includes.setdefault(src, {}).setdefault(target, f'{src}:{lineno}')


def circles(edges):
    """The strongly connected components of more than one node (Tarjan), each sorted."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges.get(v, {})):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return found


def report_circles(edges, describe):
    """A problem per circle of edges that describe(circle) names (None: allowed)."""
    for component in circles(edges):
        what = describe(component)
        if what:
            members = set(component)
            lines = [at for node in component for target, at in sorted(edges[node].items()) if target in members]
            problems.append(f'{lines[0]}: {what} include each other: {", ".join(component)} (at {", ".join(lines)})')


# Headers in a circle: one of them always sees the other half-declared.
headers = {f: {t: at for t, at in ts.items() if t.endswith('.h')} for f, ts in core_includes.items() if f.endswith('.h')}
report_circles(headers, lambda component: 'headers of core')
# Units (a header and its source) of two folders in a circle: those folders are not layered.
# A circle within one folder (a registry's source including the classes it lists) is allowed.
units = {}
for src, targets in core_includes.items():
    for target, at in targets.items():
        unit, tunit = os.path.splitext(src)[0], os.path.splitext(target)[0]
        if unit != tunit:
            units.setdefault(unit, {}).setdefault(tunit, at)


def across_folders(component):
    folders = sorted({layer_of(unit)[1] for unit in component})
    return 'files of core/' + ' and core/'.join(folders) if len(folders) > 1 else None


report_circles(units, across_folders)

for p in problems:
    print(p)
if problems:
    print(f'check-layers: {len(problems)} include(s) break the layering (docs/ARCHITECTURE.md)')
    sys.exit(1)
print('check-layers: every include follows the layering')
PYEOF
