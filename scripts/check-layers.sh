#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Fails when an #include breaks the layering of docs/ARCHITECTURE.md:
#   model <- io, analysis <- retrieval <- document/commands <- project <- library <- ui <- app
# (io and analysis know only model; retrieval knows model and analysis; document and
# commands are one layer above them; project knows the document; library knows the
# project; i18n stands alone; nothing in core includes ui or app; ui includes core and ui only),
# when a ui family includes a family it must not (UI_ALLOWED below), and when a quoted include
# names no file of the repository (nor a header the build generates).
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
    'commands': {'model', 'io', 'analysis', 'retrieval', 'document', 'commands', 'i18n', ''},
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

for p in problems:
    print(p)
if problems:
    print(f'check-layers: {len(problems)} include(s) break the layering (docs/ARCHITECTURE.md)')
    sys.exit(1)
print('check-layers: every include follows the layering')
PYEOF
