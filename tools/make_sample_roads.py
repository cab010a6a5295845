#!/usr/bin/env python3
"""Writes lksim's own sample OpenDRIVE roads into assets/roads/.

Each geometry's start (x, y, hdg) is where the one before it ends, computed
here independently of lksim (spirals by composite Simpson over 1 mm steps,
cubics from their polynomials), so the files also serve as test input.
Run from the source root: python3 tools/make_sample_roads.py
"""
import math
import os

OUT = os.path.join(os.path.dirname(__file__), "..", "assets", "roads")


def simpson(f, a, b, n=20000):
    n += n % 2
    h = (b - a) / n
    s = f(a) + f(b)
    for i in range(1, n):
        s += (4 if i % 2 else 2) * f(a + i * h)
    return s * h / 3


def end_pose(g, x, y, hdg):
    """Pose at the end of geometry g started at (x, y, hdg)."""
    kind, L = g["kind"], g["length"]
    if kind == "line":
        return x + L * math.cos(hdg), y + L * math.sin(hdg), hdg
    if kind == "arc":
        k = g["curvature"]
        h = hdg + k * L
        return x + (math.sin(h) - math.sin(hdg)) / k, y - (math.cos(h) - math.cos(hdg)) / k, h
    if kind == "spiral":
        k0, k1 = g["curvStart"], g["curvEnd"]
        c = (k1 - k0) / L
        head = lambda s: hdg + k0 * s + 0.5 * c * s * s
        dx = simpson(lambda s: math.cos(head(s)), 0, L)
        dy = simpson(lambda s: math.sin(head(s)), 0, L)
        return x + dx, y + dy, head(L)
    if kind == "poly3":
        a, b, cc, d = g["a"], g["b"], g["c"], g["d"]
        u = g["u_end"]
        v = a + b * u + cc * u * u + d * u ** 3
        dv = b + 2 * cc * u + 3 * d * u * u
        ch, sh = math.cos(hdg), math.sin(hdg)
        return x + ch * u - sh * v, y + sh * u + ch * v, hdg + math.atan2(dv, 1)
    if kind == "paramPoly3":
        p = g["p_end"]
        U = g["aU"] + g["bU"] * p + g["cU"] * p * p + g["dU"] * p ** 3
        V = g["aV"] + g["bV"] * p + g["cV"] * p * p + g["dV"] * p ** 3
        dU = g["bU"] + 2 * g["cU"] * p + 3 * g["dU"] * p * p
        dV = g["bV"] + 2 * g["cV"] * p + 3 * g["dV"] * p * p
        ch, sh = math.cos(hdg), math.sin(hdg)
        return x + ch * U - sh * V, y + sh * U + ch * V, hdg + math.atan2(dV, dU)
    raise ValueError(kind)


def poly3(a, b, c, d, u_end):
    L = simpson(lambda u: math.hypot(1, b + 2 * c * u + 3 * d * u * u), 0, u_end)
    return {"kind": "poly3", "a": a, "b": b, "c": c, "d": d, "u_end": u_end, "length": L}


def param_poly3(coef, p_end, normalized):
    g = {"kind": "paramPoly3", "p_end": p_end, **coef}
    speed = lambda p: math.hypot(g["bU"] + 2 * g["cU"] * p + 3 * g["dU"] * p * p,
                                 g["bV"] + 2 * g["cV"] * p + 3 * g["dV"] * p * p)
    # arcLength: p runs over [0, length], so the length is p's range (the
    # curve's own arc is a little longer, as in files from other tools).
    g["length"] = simpson(speed, 0, p_end) if normalized else p_end
    g["pRange"] = "normalized" if normalized else "arcLength"
    return g


def f(v):
    return ("%.10f" % v).rstrip("0").rstrip(".") if v != 0 else "0"


def geometry_xml(geoms, x, y, hdg):
    out, s = [], 0.0
    for g in geoms:
        head = '      <geometry s="%s" x="%s" y="%s" hdg="%s" length="%s">' % (f(s), f(x), f(y), f(hdg), f(g["length"]))
        k = g["kind"]
        if k == "line":
            body = "<line/>"
        elif k == "arc":
            body = '<arc curvature="%s"/>' % f(g["curvature"])
        elif k == "spiral":
            body = '<spiral curvStart="%s" curvEnd="%s"/>' % (f(g["curvStart"]), f(g["curvEnd"]))
        elif k == "poly3":
            body = '<poly3 a="%s" b="%s" c="%s" d="%s"/>' % tuple(f(g[c]) for c in "abcd")
        else:
            body = '<paramPoly3 aU="%s" bU="%s" cU="%s" dU="%s" aV="%s" bV="%s" cV="%s" dV="%s" pRange="%s"/>' % (
                tuple(f(g[c]) for c in ["aU", "bU", "cU", "dU", "aV", "bV", "cV", "dV"]) + (g["pRange"],))
        out.append(head + "\n        " + body + "\n      </geometry>")
        x, y, hdg = end_pose(g, x, y, hdg)
        s += g["length"]
    return "\n".join(out), s, (x, y, hdg)


def lane(id_, type_, widths, mark, mark_width=0.12, colour="standard", link=None):
    ws = "\n".join('            <width sOffset="%s" a="%s" b="%s" c="%s" d="%s"/>' % tuple(f(v) for v in w)
                   for w in widths)
    lk = ""
    if link:
        lk = "\n            <link>" + "".join('<%s id="%d"/>' % kv for kv in link) + "</link>"
    mk = ""
    if mark:
        if mark == "broken":
            mk = ('\n            <roadMark sOffset="0" type="broken" weight="standard" color="%s" width="%s">'
                  '<type name="broken" width="%s"><line length="3" space="9" tOffset="0" sOffset="0" rule="none" width="%s"/></type>'
                  '</roadMark>') % (colour, f(mark_width), f(mark_width), f(mark_width))
        else:
            mk = '\n            <roadMark sOffset="0" type="%s" weight="standard" color="%s" width="%s"/>' % (
                mark, colour, f(mark_width))
    return ('          <lane id="%d" type="%s" level="false">%s\n%s%s\n          </lane>' % (id_, type_, lk, ws, mk))


def section(s, left, center_mark, right, center_colour="standard"):
    c = '          <lane id="0" type="none" level="false">\n            <roadMark sOffset="0" type="%s" color="%s" width="0.12"/>\n          </lane>' % (center_mark, center_colour)
    parts = ['      <laneSection s="%s">' % f(s)]
    if left:
        parts += ["        <left>"] + left + ["        </left>"]
    parts += ["        <center>", c, "        </center>"]
    if right:
        parts += ["        <right>"] + right + ["        </right>"]
    parts.append("      </laneSection>")
    return "\n".join(parts)


def road(id_, name, geoms, start, sections, pred=None, succ=None, offset=None, extra=""):
    gx, length, end = geometry_xml(geoms, *start)
    link = ""
    if pred or succ:
        link = "    <link>\n"
        if pred:
            link += '      <predecessor elementType="road" elementId="%s" contactPoint="%s"/>\n' % pred
        if succ:
            link += '      <successor elementType="road" elementId="%s" contactPoint="%s"/>\n' % succ
        link += "    </link>\n"
    off = ""
    if offset:
        off = "".join('      <laneOffset s="%s" a="%s" b="%s" c="%s" d="%s"/>\n' % tuple(f(v) for v in o) for o in offset)
    secs = "\n".join(sections(length))
    xml = ('  <road name="%s" length="%s" id="%s" junction="-1">\n%s    <type s="0" type="motorway"/>\n'
           '    <planView>\n%s\n    </planView>\n%s    <lanes>\n%s%s\n    </lanes>\n%s  </road>') % (
        name, f(length), id_, link, gx, extra, off, secs, "")
    return xml, length, end


def document(name, roads):
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<!-- Written by lksim\'s tools/make_sample_roads.py. -->\n'
            '<OpenDRIVE>\n  <header revMajor="1" revMinor="6" name="%s" version="1.0" date="2026-12-14"/>\n%s\n</OpenDRIVE>\n'
            % (name, "\n".join(roads)))


def write(fname, text):
    with open(os.path.join(OUT, fname), "w") as fh:
        fh.write(text)


W = 3.5


def carriageway(length, centre="broken"):
    """Two lanes each way: right lanes -1 (driving), -2 shoulder; left 1 driving, 2 shoulder."""
    return [section(0, [lane(1, "driving", [(0, W, 0, 0, 0)], "solid"), lane(2, "shoulder", [(0, 1.0, 0, 0, 0)], None)],
                    centre,
                    [lane(-1, "driving", [(0, W, 0, 0, 0)], "solid"), lane(-2, "shoulder", [(0, 1.0, 0, 0, 0)], None)])]


def every_geometry():
    R = 250.0
    geoms = [
        {"kind": "line", "length": 100.0},
        {"kind": "spiral", "length": 60.0, "curvStart": 0.0, "curvEnd": 1 / R},
        {"kind": "arc", "length": 80.0, "curvature": 1 / R},
        {"kind": "spiral", "length": 60.0, "curvStart": 1 / R, "curvEnd": 0.0},
        poly3(0.0, 0.0, 6e-4, -4e-6, 100.0),
        param_poly3({"aU": 0, "bU": 1, "cU": 0, "dU": 0, "aV": 0, "bV": 0, "cV": -4e-4, "dV": 2.6e-6}, 100.0, False),
        param_poly3({"aU": 0, "bU": 120, "cU": 0, "dU": 0, "aV": 0, "bV": 0, "cV": 3.0, "dV": -2.0}, 1.0, True),
        {"kind": "line", "length": 200.0},
    ]
    # The cubics' end headings are not the next piece's start heading: chain
    # each piece at the end pose of the one before (positions are continuous;
    # headings are too, since every cubic here ends with a zero slope).
    xml, L, _ = road("1", "every geometry", geoms, (0.0, 0.0, 0.0),
                     lambda length: [section(0, [lane(1, "driving", [(0, W, 0, 0, 0)], "solid"),
                                                 lane(2, "shoulder", [(0, 1.0, 0, 0, 0)], None)],
                                             "solid solid",
                                             [lane(-1, "driving", [(0, W, 0, 0, 0)], "broken"),
                                              lane(-2, "driving", [(0, W, 0, 0, 0)], "solid"),
                                              lane(-3, "shoulder", [(0, 1.5, 0, 0, 0)], None)],
                                             center_colour="yellow")])
    write("every_geometry.xodr", document("every geometry", [xml]))
    return L


def widening():
    # Lane -1 narrows from 3.75 m to 3.0 m over 100 m (a cubic with zero slope
    # at both ends), holds 3.0 m, then widens back; lane -2 stays 3.5 m.
    dw = -0.75
    c, d = 3 * dw / 100 ** 2, -2 * dw / 100 ** 3

    def sections(length):
        return [
            section(0, [lane(1, "driving", [(0, W, 0, 0, 0)], "solid"), lane(2, "shoulder", [(0, 1.0, 0, 0, 0)], None)],
                    "solid",
                    [lane(-1, "driving", [(0, 3.75, 0, 0, 0), (150, 3.75, 0, c, d), (250, 3.0, 0, 0, 0),
                                          (450, 3.0, 0, -c, -d), (550, 3.75, 0, 0, 0)], "broken"),
                     lane(-2, "driving", [(0, W, 0, 0, 0)], "solid"),
                     lane(-3, "shoulder", [(0, 1.0, 0, 0, 0)], None)]),
        ]
    geoms = [{"kind": "line", "length": 200.0}, {"kind": "arc", "length": 200.0, "curvature": 1 / 600.0},
             {"kind": "line", "length": 400.0}]
    xml, L, _ = road("widening", "two lanes, one narrowing", geoms, (0.0, 0.0, 0.0), sections)
    write("two_lane_widening.xodr", document("two lanes, one narrowing", [xml]))
    return L


def test_track():
    # Four corners of a spiral (0 -> k), an arc (k) and a spiral (k -> 0),
    # each turning 90 deg, joined by straights: opposite straights equal, so
    # the loop closes. One road per side, each linked to the next.
    R, Ls = 120.0, 60.0
    k = 1 / R
    turn_spirals = k * Ls  # two spirals of Ls each turn k Ls / 2
    La = (math.pi / 2 - turn_spirals) * R
    straights = [300.0, 150.0, 300.0, 150.0]
    pose = (0.0, 0.0, 0.0)
    roads = []
    for i in range(4):
        geoms = [{"kind": "line", "length": straights[i]},
                 {"kind": "spiral", "length": Ls, "curvStart": 0.0, "curvEnd": k},
                 {"kind": "arc", "length": La, "curvature": k},
                 {"kind": "spiral", "length": Ls, "curvStart": k, "curvEnd": 0.0}]
        pred = ("%d" % ((i + 3) % 4 + 1), "end")
        succ = ("%d" % ((i + 1) % 4 + 1), "start")
        xml, L, pose = road("%d" % (i + 1), "track side %d" % (i + 1), geoms, pose,
                            lambda length: carriageway(length, "broken"), pred=pred, succ=succ)
        roads.append(xml)
    write("test_track.xodr", document("test track", roads))
    return pose


def ncap_straight():
    # Euro NCAP lane support: 3.5 m lanes; the test lane (-1) has a dashed line
    # on its left and a solid line on its right, a 0.5 m verge beyond.
    def sections(length):
        return [section(0, [lane(1, "driving", [(0, W, 0, 0, 0)], "solid"), lane(2, "shoulder", [(0, 0.5, 0, 0, 0)], None)],
                        "broken",
                        [lane(-1, "driving", [(0, W, 0, 0, 0)], "solid"),
                         lane(-2, "shoulder", [(0, 0.5, 0, 0, 0)], None),
                         lane(-3, "none", [(0, 3.0, 0, 0, 0)], None)])]
    xml, L, _ = road("ncap", "Euro NCAP lane support straight", [{"kind": "line", "length": 1500.0}],
                     (0.0, 0.0, 0.0), sections)
    write("ncap_straight.xodr", document("Euro NCAP lane support straight", [xml]))


def paper_case2():
    # Paper case 2's road (5 m straight, a clothoid to 80 m over 15 m, a
    # 300 m arc), its reference line on the lane's centre (lane offset 1.75 m)
    # so that it is the same road as the scenario's segments.
    geoms = [{"kind": "line", "length": 5.0}, {"kind": "spiral", "length": 15.0, "curvStart": 0.0, "curvEnd": 1 / 80.0},
             {"kind": "arc", "length": 300.0, "curvature": 1 / 80.0}]

    def sections(length):
        return [section(0, [lane(1, "shoulder", [(0, 0.5, 0, 0, 0)], None)], "solid",
                        [lane(-1, "driving", [(0, W, 0, 0, 0)], "solid"), lane(-2, "shoulder", [(0, 0.5, 0, 0, 0)], None)])]
    xml, L, _ = road("case2", "paper case 2 curve", geoms, (0.0, 0.0, 0.0), sections, offset=[(0, W / 2, 0, 0, 0)])
    write("paper_case2_curve.xodr", document("paper case 2 curve", [xml]))


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    every_geometry()
    widening()
    end = test_track()
    ncap_straight()
    paper_case2()
    print("closure of the test track: %.2e m, %.2e rad" % (math.hypot(end[0], end[1]), math.remainder(end[2], 2 * math.pi)))
