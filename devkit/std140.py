"""An independent reading of a GLSL struct's std140 layout, to hold the packers to it."""

import re

_SIZES = {"vec4": 16, "mat4": 64}  # base alignment 16 bytes, array stride = size


def std140_layout(typedef):
    """({member: (byte offset, array length)}, size) of a struct of vec4 / mat4 members and
    arrays of them (std140 adds no padding to these). Any other member type fails loudly."""
    body = re.search(r"struct\s+\w+\s*\{(.*?)\};", typedef, re.S).group(1)
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    layout, offset = {}, 0
    for member in filter(None, (m.strip() for m in body.split(";"))):
        m = re.fullmatch(r"(vec4|mat4)\s+(\w+)(?:\s*\[(\d+)\])?", member)
        assert m, f"layout check only knows vec4 and mat4 members, not {member!r}"
        count = int(m.group(3) or 1)
        layout[m.group(2)] = (offset, count)
        offset += _SIZES[m.group(1)] * count
    return layout, offset
