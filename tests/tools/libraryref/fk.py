#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Minimal BVH forward kinematics (numpy) for the recognition-feature experiment: the 8 limb
bones as unit vectors in the pelvis frame (x = hip line made orthogonal to the spine, y = spine
Hips -> Spine1, z = x cross y), 24 numbers per frame. Handles any rotation channel order."""
import os

import numpy as np

import mocaplib as ml

BONES = [('LeftArm', 'LeftForeArm'), ('LeftForeArm', 'LeftHand'), ('RightArm', 'RightForeArm'),
         ('RightForeArm', 'RightHand'), ('LeftUpLeg', 'LeftLeg'), ('LeftLeg', 'LeftFoot'),
         ('RightUpLeg', 'RightLeg'), ('RightLeg', 'RightFoot')]


def parse(path):
    joints, stack, chans, motion = [], [], [], []
    with open(path) as f:
        lines = [l.strip() for l in f.read().replace('\r', '').split('\n')]
    i = 0
    while i < len(lines):
        t = lines[i].split()
        if not t:
            i += 1
            continue
        if t[0] in ('ROOT', 'JOINT'):
            joints.append({'name': t[1], 'parent': stack[-1] if stack else -1, 'offset': None, 'ch': []})
            cur = len(joints) - 1
        elif t[0] == 'End':
            joints.append({'name': None, 'parent': stack[-1], 'offset': None, 'ch': []})
            cur = len(joints) - 1
        elif t[0] == '{':
            stack.append(cur)
        elif t[0] == '}':
            stack.pop()
        elif t[0] == 'OFFSET':
            joints[stack[-1]]['offset'] = np.array([float(v) for v in t[1:4]])
        elif t[0] == 'CHANNELS':
            j = stack[-1]
            joints[j]['ch'] = [(len(chans) + k, c) for k, c in enumerate(t[2:])]
            chans += t[2:]
        elif t[0] == 'MOTION':
            motion = [l for l in lines[i + 3:] if l]
            break
        i += 1
    data = np.array([[float(v) for v in l.split()] for l in motion])
    return joints, data


def rot(axis, deg):
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros((len(a), 3, 3))
    i = 'XYZ'.index(axis)
    j, k = [(1, 2), (2, 0), (0, 1)][i]
    R[:, i, i] = 1
    R[:, j, j], R[:, j, k], R[:, k, j], R[:, k, k] = c, -s, s, c
    return R


def positions(joints, data):
    n = len(data)
    P, Rw = {}, {}
    for idx, jt in enumerate(joints):
        R = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
        tr = np.zeros((n, 3))
        for col, c in jt['ch']:
            if c.endswith('position'):
                tr[:, 'XYZ'.index(c[0])] = data[:, col]
            else:
                R = R @ rot(c[0], data[:, col])
        p = jt['parent']
        if p < 0:
            P[idx] = tr + jt['offset']
            Rw[idx] = R
        else:
            P[idx] = P[p] + np.einsum('nij,j->ni', Rw[p], jt['offset'])
            Rw[idx] = Rw[p] @ R
    return {jt['name']: P[i] for i, jt in enumerate(joints) if jt['name']}


def directions(take):
    """frames x 24: the 8 limb bones as unit vectors in the pelvis frame; cached."""
    path = os.path.join(ml.CACHE, take + '.dir.npy')
    if os.path.exists(path):
        return np.load(path)
    joints, data = parse(os.path.join(ml.TAKE_DIR, take + '.bvh'))
    P = positions(joints, data)
    y = P['Spine1'] - P['Hips']
    y /= np.linalg.norm(y, axis=1, keepdims=True)
    x = P['LeftUpLeg'] - P['RightUpLeg']
    x -= (x * y).sum(1, keepdims=True) * y
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    z = np.cross(x, y)
    out = []
    for a, b in BONES:
        v = P[b] - P[a]
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        out.append(np.stack([(v * x).sum(1), (v * y).sum(1), (v * z).sum(1)], 1))
    d = np.hstack(out)
    np.save(path, d)
    return d


def rest_lengths(take):
    """The rest-pose lengths (every channel 0) of the 8 limb bones and the spine: who performed
    the take (the takes of one performer share a skeleton)."""
    joints, data = parse(os.path.join(ml.TAKE_DIR, take + '.bvh'))
    P = positions(joints, np.zeros((1, data.shape[1])))
    return np.array([np.linalg.norm(P[b][0] - P[a][0]) for a, b in BONES + [('Hips', 'Spine1')]])


def check_angles(take):
    """Max |angle(bone, spine) - CLI angle| in degrees, to validate the FK (spine = Hips->Spine1
    may differ from the product's Root->Chest, so this is a sanity check of the shape)."""
    joints, data = parse(os.path.join(ml.TAKE_DIR, take + '.bvh'))
    P = positions(joints, data)
    th, _ = ml.features(take)
    res = {}
    for chest in ('Spine', 'Spine1', 'Neck', 'Neck1'):
        c = P[chest] - P['Hips']
        errs = []
        for k, (a, b) in enumerate(BONES):
            v = P[b] - P[a]
            cos = (v * c).sum(1) / np.linalg.norm(v, axis=1) / np.linalg.norm(c, axis=1)
            errs.append(np.abs(np.degrees(np.arccos(np.clip(cos, -1, 1))) - np.degrees(th[:, k])).max())
        res[chest] = max(errs)
    return res


if __name__ == '__main__':
    print(check_angles('13_30'))
