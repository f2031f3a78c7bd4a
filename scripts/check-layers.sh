#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Fails when an #include breaks the layering of docs/ARCHITECTURE.md:
#   model <- io, analysis <- retrieval <- document/commands <- project <- library <- ui <- app
# (io and analysis know only model; retrieval knows model and analysis; document and
# commands are one layer above them; project knows the document; library knows the
# project; i18n stands alone; nothing in core includes ui or app; ui includes core and ui only).
# Prints every offending include as file:line: and exits 1 when there is one.
set -e
cd "$(dirname "$0")/.."
exec python3 - "$@" <<'EOF'
import os, re, sys

ROOTS = {'core': 'core', 'ui': 'ui'}
CORE_DIRS = {'model', 'io', 'analysis', 'retrieval', 'document', 'commands', 'project', 'library', 'i18n'}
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
include = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
problems = []


def layer_of(path):
    """('core', folder) or ('ui', '') or ('app', '') for a repository path."""
    parts = path.split('/')
    if parts[0] == 'core':
        return 'core', parts[1] if len(parts) > 2 else ''
    return parts[0], ''


def resolve(src, name):
    """The repository path an include names, or None for a generated/unknown header."""
    here = os.path.join(os.path.dirname(src), name)
    if os.path.exists(here):
        return os.path.normpath(here)
    for root in ('core', 'ui'):
        candidate = os.path.join(root, name)
        if os.path.exists(candidate):
            return os.path.normpath(candidate)
    return None


for top in ('core', 'ui', 'app'):
    for dirpath, _, files in os.walk(top):
        for f in sorted(files):
            if not f.endswith(('.h', '.cpp', '.in')):
                continue
            src = os.path.join(dirpath, f)
            kind, folder = layer_of(src)
            with open(src, encoding='utf-8') as fh:
                for lineno, line in enumerate(fh, 1):
                    m = include.match(line)
                    if not m:
                        continue
                    target = resolve(src, m.group(1))
                    if target is None:
                        continue
                    tkind, tfolder = layer_of(target)
                    ok = True
                    if kind == 'core':
                        ok = tkind == 'core' and tfolder in ALLOWED.get(folder, set())
                    elif kind == 'ui':
                        ok = tkind in ('core', 'ui')
                    if not ok:
                        problems.append(f'{src}:{lineno}: {folder or kind} must not include {target}')

for p in problems:
    print(p)
if problems:
    print(f'check-layers: {len(problems)} include(s) break the layering (docs/ARCHITECTURE.md)')
    sys.exit(1)
print('check-layers: every include follows the layering')
EOF
