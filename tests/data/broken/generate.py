#!/usr/bin/env python3
"""Regenerates the broken-BVH corpus and its README table (run from this folder).

Each case is a small, valid base file with exactly one defect. Expected line and
column are computed here, independently of the C++ reader, from the position of
the defect: 1-based lines (CR, LF, CRLF each end one line), 1-based columns in
characters. tst_bvhreader.cpp holds the same table.
"""
import os, re

BASE = """HIERARCHY
ROOT Hips
{
\tOFFSET 0.0 0.0 0.0
\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
\tJOINT Head
\t{
\t\tOFFSET 0.0 12.0 0.0
\t\tCHANNELS 3 Zrotation Yrotation Xrotation
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0.0 3.0 0.0
\t\t}
\t}
}
MOTION
Frames: 3
Frame Time: 0.0333333
0.0 90.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0
1.0 91.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0
2.0 92.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0
"""

cases = []  # (file, bytes, marker index, what, message fragment)


def position(data, index):
    """1-based line/column of byte index, the way an editor counts them."""
    line, start = 1, 0
    i = 0
    while i < index:
        c = data[i:i + 1]
        if c == b'\n' or (c == b'\r' and data[i + 1:i + 2] != b'\n'):
            line += 1
            start = i + 1
        i += 1
    col = 1 + sum(1 for b in data[start:index] if (b & 0xC0) != 0x80)
    return line, col


def add(name, text, at, what, fragment, column=True):
    data = text.encode('utf-8') if isinstance(text, str) else text
    if isinstance(at, str):
        idx = data.index(at.encode('utf-8'))
    else:
        idx = at if at >= 0 else len(data) + at + 1
    line, col = position(data, idx)
    cases.append((name, data, line, col if column else 0, what, fragment))


def replace_line(n, new):
    lines = BASE.split('\n')
    lines[n - 1] = new
    return '\n'.join(lines)


def remove_line(n):
    lines = BASE.split('\n')
    del lines[n - 1]
    return '\n'.join(lines)


def cut_after_line(n):
    return '\n'.join(BASE.split('\n')[:n]) + '\n'


add('empty.bvh', '', 0, 'empty file', 'the file is empty')
add('whitespace_only.bvh', '  \n\n \t\n', -1, 'only blanks and line breaks', 'contains only whitespace')
garbage = bytes([0x00, 0x13, 0x89, 0xfe, 0x42, 0x00, 0xff, 0x7f]) * 64
add('binary_garbage.bvh', garbage, 0, 'binary bytes instead of text', 'expected HIERARCHY')
add('utf16.bvh', b'\xff\xfe' + 'HIERARCHY\r\n'.encode('utf-16-le'), 0, 'UTF-16 text (BOM FF FE)', 'UTF-16')
add('missing_hierarchy.bvh', BASE.replace('HIERARCHY\n', ''), 0, 'file starts with ROOT', 'expected HIERARCHY')
add('no_root.bvh', 'HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.1\n', 'MOTION', 'HIERARCHY without any ROOT', 'has no ROOT')
add('missing_motion.bvh', cut_after_line(15), -1, 'hierarchy only, MOTION missing', 'expected ROOT or MOTION, found end of file')
add('truncated_hierarchy.bvh', cut_after_line(9), -1, 'file ends inside a joint', "ends inside joint 'Head' opened at line 6")
t = cut_after_line(7) + '\t\tOFFSET 0.0 12.0'
add('truncated_in_offset.bvh', t, -1, 'file ends inside an OFFSET', "ends inside the OFFSET of joint 'Head'")
t = cut_after_line(20) + '2.0 92.0 2.0 3.0'
add('truncated_motion_row.bvh', t, -1, 'file ends in the middle of the last row', 'ends in the middle of frame 2 (4 of 9 values)')
add('truncated_after_frames.bvh', cut_after_line(17), -1, 'file ends after Frames:', "expected 'Frame Time:' after the frame count, found end of file")
add('frames_without_rows.bvh', cut_after_line(18), -1, 'Frames: 3 but no rows at all', 'no motion rows follow')
add('extra_closing_brace.bvh', BASE.replace('}\nMOTION', '}\n}\nMOTION'), '}\nMOTION', 'one } too many', "unexpected '}' outside of any joint")
add('missing_closing_brace.bvh', remove_line(15), 'MOTION', 'the root is never closed', "expected '}' to close joint 'Hips' opened at line 2, found 'MOTION'")
t = BASE.replace('1.0 91.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0', '1.0 91.0 1.0 2.0 3.0 4.0 5.0 6.0')
add('too_few_values.bvh', t, '1.0 91.0 1.0 2.0 3.0 4.0 5.0 6.0\n', 'a row with 8 of 9 values', 'frame 1 has 8 values, expected 9')
cases[-1] = cases[-1][:2] + (20, len('1.0 91.0 1.0 2.0 3.0 4.0 5.0 6.0') + 1) + cases[-1][4:]
t = BASE.replace('0.0 90.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0', '0.0 90.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 99.0')
add('too_many_values.bvh', t, '99.0', 'a row with 10 values', 'frame 0 has more than the 9 values')
t = BASE.replace('2.0 92.0 2.0 3.0 4.0 5.0', '2.0 92.0 2.0 3.0 abc 5.0')
add('letter_in_value.bvh', t, 'abc', 'letters where a number belongs', "expected a number in frame 2, found 'abc'")
t = BASE.replace('2.0 92.0 2.0 3.0 4.0 5.0', '2.0 92.0 2.0 3.0 4.0f 5.0')
add('number_with_suffix.bvh', t, '4.0f', 'a number glued to a letter', "found '4.0f'")
t = BASE.replace('1.0 91.0 1.0 2.0', '1.0 91,5 1.0 2.0')
add('decimal_comma.bvh', t, '91,5', 'decimal comma (German locale export)', 'not a comma')
t = BASE.replace('1.0 91.0 1.0 2.0', '1.0 nan 1.0 2.0')
add('nan_value.bvh', t, 'nan', 'NaN in a row', "contains 'nan', which is not a finite number")
t = BASE.replace('2.0 92.0 2.0 3.0', '2.0 92.0 -inf 3.0')
add('inf_value.bvh', t, '-inf', '-inf in a row', "contains '-inf', which is not a finite number")
t = BASE.replace('2.0 92.0 2.0 3.0', '2.0 92.0 1e39 3.0')
add('value_out_of_range.bvh', t, '1e39', 'a value beyond float range', "'1e39' in frame 2 is out of range")
t = replace_line(8, '\t\tOFFSET 0.0 NaN 0.0')
add('nan_offset.bvh', t, 'NaN', 'NaN in an OFFSET', "OFFSET of joint 'Head' is not a finite number")
t = replace_line(8, '\t\tOFFSET 0.0 twelve 0.0')
add('offset_letters.bvh', t, 'twelve', 'a word inside OFFSET', "OFFSET of joint 'Head' needs 3 numbers; found 'twelve'")
add('frames_absurd.bvh', BASE.replace('Frames: 3', 'Frames: 99999999999'), '99999999999', 'absurd frame count', 'Frames: 99999999999 is more than the 50000000 frames')
add('frames_overflow.bvh', BASE.replace('Frames: 3', 'Frames: 99999999999999999999999'), '99999', 'frame count beyond 64 bits', 'is more than the 50000000 frames')
add('frames_negative.bvh', BASE.replace('Frames: 3', 'Frames: -5'), '-5', 'negative frame count', 'cannot be negative')
add('frames_not_a_number.bvh', BASE.replace('Frames: 3', 'Frames: many'), 'many', 'a word as frame count', "expected the number of frames after 'Frames:', found 'many'")
add('missing_frames_line.bvh', remove_line(17), 'Frame Time', 'MOTION without Frames:', "expected 'Frames:' after MOTION, found 'Frame'")
add('frame_time_zero.bvh', BASE.replace('Frame Time: 0.0333333', 'Frame Time: 0'), 'Frame Time: 0' + '\n' and 'e: 0', 'zero frame time', 'frame time must be positive')
cases[-1] = cases[-1][:2] + (18, len('Frame Time: ') + 1) + cases[-1][4:]
add('frame_time_negative.bvh', BASE.replace('Frame Time: 0.0333333', 'Frame Time: -0.0333333'), '-0.0333333', 'negative frame time', "frame time must be positive, found '-0.0333333'")
add('frame_time_nan.bvh', BASE.replace('Frame Time: 0.0333333', 'Frame Time: nan'), 'nan', 'NaN frame time', 'frame time must be a finite number')
add('text_after_frame_time.bvh', BASE.replace('Frame Time: 0.0333333', 'Frame Time: 0.0333333 fps'), 'fps', 'junk after the frame time', "unexpected 'fps' after the frame time")
t = replace_line(5, '\tCHANNELS 6 Xposition Yposition Zposition')
add('channels_count_mismatch.bvh', t, '6 Xposition', 'CHANNELS 6 with three names', 'CHANNELS declares 6 channels but the line lists 3')
t = replace_line(9, '\t\tCHANNELS 2 Zrotation Yrotation Xrotation')
add('channels_count_extra_names.bvh', t, '2 Zrotation', 'CHANNELS 2 with three names', 'CHANNELS declares 2 channels but the line lists more')
t = replace_line(9, '\t\tCHANNELS 7 Zrotation Yrotation Xrotation')
add('channels_count_out_of_range.bvh', t, '7 Zrotation', 'CHANNELS 7', 'CHANNELS 7 is out of range')
t = replace_line(9, '\t\tCHANNELS three Zrotation Yrotation Xrotation')
add('channels_count_not_a_number.bvh', t, 'three', 'CHANNELS without a count', "expected the number of channels after CHANNELS, found 'three'")
t = replace_line(9, '\t\tCHANNELS 3 Zrotation Wrotation Xrotation')
add('unknown_channel.bvh', t, 'Wrotation', 'unknown channel name', "unknown channel 'Wrotation'")
t = replace_line(9, '\t\tCHANNELS 3 Zrotation Zrotation Xrotation')
add('duplicate_channel.bvh', t, 'Zrotation Xrotation', 'the same channel twice', "channel 'Zrotation' appears twice in joint 'Head'")
t = BASE.replace('\t\t\tOFFSET 0.0 3.0 0.0\n', '\t\t\tOFFSET 0.0 3.0 0.0\n\t\t\tCHANNELS 1 Xrotation\n')
add('endsite_with_channels.bvh', t, 'CHANNELS 1', 'an End Site with CHANNELS', 'an End Site cannot have CHANNELS')
t = BASE.replace('\t\t\tOFFSET 0.0 3.0 0.0\n', '\t\t\tOFFSET 0.0 3.0 0.0\n\t\t\tJOINT Hat\n')
add('endsite_with_joint.bvh', t, 'JOINT Hat', 'a JOINT inside an End Site', 'an End Site cannot have child joints')
add('missing_offset.bvh', remove_line(8), '}\n\t}\n}', 'a joint without OFFSET', "joint 'Head' has no OFFSET")
lines = remove_line(8).split('\n')
cases[-1] = cases[-1][:2] + (13, 2) + cases[-1][4:]  # the '}' closing Head
t = BASE.replace('\t\tOFFSET 0.0 12.0 0.0\n', '\t\tOFFSET 0.0 12.0 0.0\n\t\tOFFSET 0.0 1.0 0.0\n')
add('duplicate_offset.bvh', t, 'OFFSET 0.0 1.0', 'two OFFSETs in one joint', "joint 'Head' has a second OFFSET")
add('missing_joint_name.bvh', replace_line(6, '\tJOINT'), -1, 'JOINT without a name', 'expected a joint name after JOINT')
cases[-1] = cases[-1][:2] + (6, len('\tJOINT') + 1) + cases[-1][4:]
add('missing_open_brace.bvh', remove_line(7), '\t\tOFFSET 0.0 12.0', "no '{' after JOINT", "expected '{' after 'Head', found 'OFFSET'")
cases[-1] = cases[-1][:2] + (7, 3) + cases[-1][4:]
add('unexpected_keyword.bvh', replace_line(8, '\t\tROTATION 0.0 12.0 0.0'), 'ROTATION', 'unknown keyword in a joint', "unexpected 'ROTATION' in joint 'Head'")
add('end_without_site.bvh', replace_line(10, '\t\tEnd Sight'), 'Sight', "'End' not followed by 'Site'", "expected 'Site' after 'End', found 'Sight'")
t = BASE.replace('2.0 92.0 2.0 3.0', '2.0 92.0 2.0 \x003.0')
add('nul_in_motion.bvh', t, '\x00', 'a NUL byte inside a row', "expected a number in frame 2, found '\\x00")

# 10,000 levels: complete and balanced, so only the depth limit rejects it.
depth = 10000
parts = ['HIERARCHY\nROOT j0\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Zrotation Xrotation Yrotation\n']
for i in range(1, depth):
    parts.append('JOINT j%d {\nOFFSET 0 1 0\n' % i)
parts.append('End Site {\nOFFSET 0 1 0\n}\n')
parts.append('}\n' * depth)
parts.append('MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n')
t = ''.join(parts)
add('deep_nesting.bvh', t, 'JOINT j256 {', '10,000 nested joints (limit 256)', 'nested more than 256 levels deep')

parts = ['HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Zrotation Xrotation Yrotation\n']
for i in range(1, 1100):
    parts.append('\tJOINT j%d\n\t{\n\t\tOFFSET 0 1 0\n\t}\n' % i)
parts.append('}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n')
add('too_many_joints.bvh', ''.join(parts), 'JOINT j1024\n', '1,100 joints (limit 1,024)', 'more than 1024 joints')

for name, data, *_ in cases:
    with open(name, 'wb') as f:
        f.write(data)

old = open('README.md').read() if os.path.exists('README.md') else ''
kept = old[old.index('\n## Full messages'):] if '\n## Full messages' in old else ''
with open('README.md', 'w') as f:
    f.write('# Broken BVH corpus\n\n'
            'One defect per file; each must give a LoadError (never a crash, an exception or a huge\n'
            'allocation) whose `file:line:col: message` contains the line, column and message\n'
            'below. Checked by `tests/core/tst_bvhreader.cpp` (`brokenFiles`). Regenerate with\n'
            '`python3 generate.py` in this folder; all files are derived from one small valid\n'
            'file (a root with 6 channels, one joint, one End Site, 3 frames), written for MocapCut.\n'
            'Column 0 means the message has no column.\n\n'
            '| file | exercises | line | column | expected message contains |\n|---|---|---|---|---|\n')
    for name, data, line, col, what, frag in cases:
        f.write('| %s | %s | %d | %d | %s |\n' % (name, what, line, col, frag.replace('|', '\\|')))
    f.write(kept)

for name, data, line, col, what, frag in cases:
    esc = frag.replace('\\', '\\\\').replace('"', '\\"')
    print('        QTest::newRow("%s") << "%s" << %d << %d << QStringLiteral("%s");' % (name, name, line, col, esc))
