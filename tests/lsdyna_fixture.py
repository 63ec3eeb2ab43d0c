"""lsdyna_fixture.py -- write made-up LS-DYNA ASCII results (nodout, rwforc, matsum) in the
layouts of tests/data/lsdyna/README.md (LSTC's l2a.c printf formats), for the read-back
tests of aems fe on member-crush and mesh-study folders (tests/t_fe_members.sh). The values
are invented by each test; only the layout is LS-DYNA's."""

HEAD = (" aems fixture (made-up values in the layout of LS-DYNA's ASCII output)\n"
        "                         ls-dyna (version R13.1.0 )     date 12/21/2026\n\n")


def legend(items):
    s = "{BEGIN LEGEND\n Entity #        Title\n"
    for i, title in items:
        s += "%9d     %s\n" % (i, title)
    return s + "{END LEGEND}\n\n\n\n"


def nodout(path, nodes, times, dx):
    """nodes: ids; dx[j][k]: x-displacement of node k at times[j] (deck units)."""
    s = HEAD + legend([(n, "node %d" % n) for n in nodes])
    for j, t in enumerate(times):
        stamp = (" n o d a l   p r i n t   o u t   f o r   t i m e  s t e p%8d"
                 "                              ( at time%12.5E )\n" % (j, t))
        s += "\n" + stamp + "\n"
        s += (" nodal point  x-disp     y-disp      z-disp      x-vel       y-vel       z-vel"
              "      x-accl      y-accl      z-accl      x-coor      y-coor      z-coor\n")
        for k, n in enumerate(nodes):
            vals = [dx[j][k]] + [0.0] * 11
            s += "%9d%13.4E" % (n, vals[0]) + "".join("%12.4E" % v for v in vals[1:]) + "\n"
        s += "\n\n\n" + stamp + "\n"
        s += (" nodal point  x-rot      y-rot       z-rot       x-rot vel   y-rot vel   z-rot vel"
              "   x-rot acc   y-rot acc   z-rot acc\n")
        for n in nodes:
            s += "%9d%13.4E" % (n, 0.0) + "".join("%12.4E" % 0.0 for _ in range(8)) + "\n"
        s += "\n\n"
    open(path, "w").write(s)


def rwforc(path, times, fn):
    s = HEAD + legend([(1, "rigid wall x = 0, normal +x")])
    s += "    time       wall#   normal-force    x-force        y-force        z-force\n"
    for t, f in zip(times, fn):
        s += "%12.5E%8d%15.6E%15.6E%15.6E%15.6E\n" % (t, 1, f, f, 0.0, 0.0)
    open(path, "w").write(s)


def matsum(path, parts, times, ie):
    """parts: [(id, title)]; ie[j][k]: internal energy of part k at times[j]."""
    s = HEAD + legend(parts)
    for j, t in enumerate(times):
        s += " time =%13.4E\n" % t
        for k, (pid, _) in enumerate(parts):
            s += " mat.#=%5d   " % pid + "          inten=%13.4E     kinen=%13.4E\n" % (ie[j][k], 0.0)
            s += " x-mom=%13.4E     y-mom=%13.4E     z-mom=%13.4E\n" % (0.0, 0.0, 0.0)
            s += " x-rbv=%13.4E     y-rbv=%13.4E     z-rbv=%13.4E\n" % (0.0, 0.0, 0.0)
            s += "                         hgeng=%13.4E     +mass=%13.4E\n" % (0.0, 0.0)
        s += "\n\n"
    open(path, "w").write(s)


def secforc(path, sections, times, fx):
    """sections: [(id, title)]; fx[j][k]: x-force of section k at times[j] (deck units)."""
    s = HEAD + legend(sections)
    s += (" line#1  section#     time        x-force     y-force     z-force    magnitude\n"
          " line#2  resultant  moments       x-moment    y-moment    z-moment   magnitude\n"
          " line#3  centroids                x           y           z            area  \n")
    for j, t in enumerate(times):
        for k, (sid, _) in enumerate(sections):
            f = fx[j][k]
            s += "%12d%15.5E" % (sid, t) + "%15.4E%12.4E%12.4E%12.4E\n" % (f, 0.0, 0.0, abs(f))
            s += "global system              " + "%15.4E%12.4E%12.4E%12.4E\n" % (0.0, 0.0, 0.0, 0.0)
            s += " " * 27 + "%15.4E%12.4E%12.4E%12.4E\n" % (0.0, 0.0, 0.0, 1.0)
            s += "\n"
    open(path, "w").write(s)


def deck_info(path):
    """History node ids and (part id, title) of an aems LS-DYNA deck."""
    lines = open(path).read().split("\n")
    data = lambda i, k=0: [l for l in lines[i + 1:i + 12] if not l.startswith("$")][k]
    h = data(lines.index("*DATABASE_HISTORY_NODE"))
    hist = [int(h[k:k + 10]) for k in range(0, len(h), 10) if h[k:k + 10].strip()]
    parts = []
    for i, l in enumerate(lines):
        if l == "*PART":
            parts.append((int(data(i, 1)[0:10]), data(i).strip()))
    return hist, parts
