*KEYWORD
$ aems 0.1.0 -- LS-DYNA / OpenRadioss keyword deck of the designed front structure
$ Units: mm-ms-kg (length mm, time ms, mass kg, force kN, stress GPa, energy J)
$ Template: templates/lsdyna/main.k (control cards and output requests; edit a copy and
$ pass it with aems export --templates DIR). Mesh and design data come from aems.
$ Mass balance (kg): LMS m1 + m2 = 820.000000 + 205.000000 = 1025.000000
$   body lumped 818.046528 + region-1 shells 1.953472 = m1
$   engine lumped 205.000000 + region-2 shells 0.000000 + bumper 0.000000 = m2
*TITLE
Paper validation case (Tables 4 and 5)
*CONTROL_UNITS
$#  length      time      mass      temp
        mm        ms        kg         K
*CONTROL_TERMINATION
$#  endtim    endcyc     dtmin    endeng    endmas
     200.0         0       0.0       0.0       0.0
*CONTROL_TIMESTEP
$#  dtinit    tssfac      isdo    tslimt     dt2ms      lctm     erode     ms1st
       0.0       0.9         0       0.0       0.0         0         0         0
*CONTROL_HOURGLASS
$#     ihq        qh
         4       0.1
*CONTROL_ENERGY
$#    hgen      rwen    slnten     rylen
         2         2         2         1
*CONTROL_CONTACT
$ RWPNAL > 0: nodes of rigid bodies (the bumper, engine and body main nodes) meet the rigid
$ wall by penalty; with 0 LS-DYNA would let them pass through the wall.
$#  slsfac    rwpnal    islchk    shlthk    penopt    thkchg     orien    enmass
       0.1       1.0         1         0         1         0         1         0
*CONTROL_SHELL
$ crash settings: ISTUPD 1 (shell thickness follows the membrane strain), BWC 1
$ (Belytschko-Wong-Chiang warping stiffness of the Belytschko-Tsay shells)
$#  wrpang     esort     irnxx    istupd    theory       bwc     miter      proj
      20.0         0        -1         1         2         1         1         0
$ history at a fixed interval of at most 0.1 ms whatever t_end (CFC 60 wants >= 10 kHz)
*DATABASE_GLSTAT
$#      dt    binary      lcur     ioopt
       0.1         1         0         1
*DATABASE_MATSUM
$#      dt    binary      lcur     ioopt
       0.1         1         0         1
*DATABASE_RWFORC
$#      dt    binary      lcur     ioopt
       0.1         1         0         1
*DATABASE_NODOUT
$#      dt    binary      lcur     ioopt
       0.1         1         0         1
*DATABASE_SECFORC
$ member section forces (*DATABASE_CROSS_SECTION_PLANE_ID, section id = part id)
$#      dt    binary      lcur     ioopt
       0.1         1         0         1
*DATABASE_RBDOUT
$#      dt    binary      lcur     ioopt
       0.1         1         0         1
*DATABASE_RCFORC
$#      dt    binary      lcur     ioopt
       0.1         1         0         1
*DATABASE_HISTORY_NODE
$ engine CG, body CG, bumper reference (aems fe reads them in this order)
$#     id1       id2       id3
        81        82
*DATABASE_BINARY_D3PLOT
$#      dt      lcdt      beam     npltc    psetid
       4.0         0         0         0         0
*MAT_PIECEWISE_LINEAR_PLASTICITY
$#     mid        ro         e        pr      sigy      etan      fail      tdel
         1  7.85e-06     210.0       0.3      0.18       0.0       0.0       0.0
$#       c         p      lcss      lcsr        vp
    0.0404       5.0         0         0       0.0
$#    eps1      eps2      eps3      eps4      eps5      eps6      eps7      eps8
       0.0       0.2       1.0       0.0       0.0       0.0       0.0       0.0
$#     es1       es2       es3       es4       es5       es6       es7       es8
      0.18       0.3       0.3       0.0       0.0       0.0       0.0       0.0
*PART
k1p (member k1p, region 1, t 1.5 mm)
$#     pid     secid       mid     eosid      hgid      grav    adpopt      tmid
         1         1         1         0         0         0         0         0
*SECTION_SHELL
$#   secid    elform      shrf       nip     propt   qr/irid     icomp     setyp
         1         2    0.8333         5       1.0         0         0         1
$#      t1        t2        t3        t4      nloc     marea      idof    edgset
       1.5       1.5       1.5       1.5       0.0       0.0       0.0         0
*NODE
$#   nid               x               y               z
       1    1.0000000000  -44.2500000000  275.7500000000
       2    1.0000000000    0.0000000000  275.7500000000
       3    1.0000000000   44.2500000000  275.7500000000
       4    1.0000000000   44.2500000000  325.2500000000
       5    1.0000000000   44.2500000000  374.7500000000
       6    1.0000000000   44.2500000000  424.2500000000
       7    1.0000000000    0.0000000000  424.2500000000
       8    1.0000000000  -44.2500000000  424.2500000000
       9    1.0000000000  -44.2500000000  374.7500000000
      10    1.0000000000  -44.2500000000  325.2500000000
      11   51.0000000000  -44.2500000000  275.7500000000
      12   51.0000000000    0.0000000000  275.7500000000
      13   51.0000000000   44.2500000000  275.7500000000
      14   51.0000000000   44.2500000000  325.2500000000
      15   51.0000000000   44.2500000000  374.7500000000
      16   51.0000000000   44.2500000000  424.2500000000
      17   51.0000000000    0.0000000000  424.2500000000
      18   51.0000000000  -44.2500000000  424.2500000000
      19   51.0000000000  -44.2500000000  374.7500000000
      20   51.0000000000  -44.2500000000  325.2500000000
      21  101.0000000000  -44.2500000000  275.7500000000
      22  101.0000000000    0.0000000000  275.7500000000
      23  101.0000000000   44.2500000000  275.7500000000
      24  101.0000000000   44.2500000000  325.2500000000
      25  101.0000000000   44.2500000000  374.7500000000
      26  101.0000000000   44.2500000000  424.2500000000
      27  101.0000000000    0.0000000000  424.2500000000
      28  101.0000000000  -44.2500000000  424.2500000000
      29  101.0000000000  -44.2500000000  374.7500000000
      30  101.0000000000  -44.2500000000  325.2500000000
      31  151.0000000000  -44.2500000000  275.7500000000
      32  151.0000000000    0.0000000000  275.7500000000
      33  151.0000000000   44.2500000000  275.7500000000
      34  151.0000000000   44.2500000000  325.2500000000
      35  151.0000000000   44.2500000000  374.7500000000
      36  151.0000000000   44.2500000000  424.2500000000
      37  151.0000000000    0.0000000000  424.2500000000
      38  151.0000000000  -44.2500000000  424.2500000000
      39  151.0000000000  -44.2500000000  374.7500000000
      40  151.0000000000  -44.2500000000  325.2500000000
      41  201.0000000000  -44.2500000000  275.7500000000
      42  201.0000000000    0.0000000000  275.7500000000
      43  201.0000000000   44.2500000000  275.7500000000
      44  201.0000000000   44.2500000000  325.2500000000
      45  201.0000000000   44.2500000000  374.7500000000
      46  201.0000000000   44.2500000000  424.2500000000
      47  201.0000000000    0.0000000000  424.2500000000
      48  201.0000000000  -44.2500000000  424.2500000000
      49  201.0000000000  -44.2500000000  374.7500000000
      50  201.0000000000  -44.2500000000  325.2500000000
      51  251.0000000000  -44.2500000000  275.7500000000
      52  251.0000000000    0.0000000000  275.7500000000
      53  251.0000000000   44.2500000000  275.7500000000
      54  251.0000000000   44.2500000000  325.2500000000
      55  251.0000000000   44.2500000000  374.7500000000
      56  251.0000000000   44.2500000000  424.2500000000
      57  251.0000000000    0.0000000000  424.2500000000
      58  251.0000000000  -44.2500000000  424.2500000000
      59  251.0000000000  -44.2500000000  374.7500000000
      60  251.0000000000  -44.2500000000  325.2500000000
      61  301.0000000000  -44.2500000000  275.7500000000
      62  301.0000000000    0.0000000000  275.7500000000
      63  301.0000000000   44.2500000000  275.7500000000
      64  301.0000000000   44.2500000000  325.2500000000
      65  301.0000000000   44.2500000000  374.7500000000
      66  301.0000000000   44.2500000000  424.2500000000
      67  301.0000000000    0.0000000000  424.2500000000
      68  301.0000000000  -44.2500000000  424.2500000000
      69  301.0000000000  -44.2500000000  374.7500000000
      70  301.0000000000  -44.2500000000  325.2500000000
      71  351.0000000000  -44.2500000000  275.7500000000
      72  351.0000000000    0.0000000000  275.7500000000
      73  351.0000000000   44.2500000000  275.7500000000
      74  351.0000000000   44.2500000000  325.2500000000
      75  351.0000000000   44.2500000000  374.7500000000
      76  351.0000000000   44.2500000000  424.2500000000
      77  351.0000000000    0.0000000000  424.2500000000
      78  351.0000000000  -44.2500000000  424.2500000000
      79  351.0000000000  -44.2500000000  374.7500000000
      80  351.0000000000  -44.2500000000  325.2500000000
      81    1.0000000000    0.0000000000  350.0000000000
      82  351.0000000000    0.0000000000  350.0000000000
*ELEMENT_SHELL
$#   eid     pid      n1      n2      n3      n4
       1       1       1       2      12      11
       2       1       2       3      13      12
       3       1       3       4      14      13
       4       1       4       5      15      14
       5       1       5       6      16      15
       6       1       6       7      17      16
       7       1       7       8      18      17
       8       1       8       9      19      18
       9       1       9      10      20      19
      10       1      10       1      11      20
      11       1      11      12      22      21
      12       1      12      13      23      22
      13       1      13      14      24      23
      14       1      14      15      25      24
      15       1      15      16      26      25
      16       1      16      17      27      26
      17       1      17      18      28      27
      18       1      18      19      29      28
      19       1      19      20      30      29
      20       1      20      11      21      30
      21       1      21      22      32      31
      22       1      22      23      33      32
      23       1      23      24      34      33
      24       1      24      25      35      34
      25       1      25      26      36      35
      26       1      26      27      37      36
      27       1      27      28      38      37
      28       1      28      29      39      38
      29       1      29      30      40      39
      30       1      30      21      31      40
      31       1      31      32      42      41
      32       1      32      33      43      42
      33       1      33      34      44      43
      34       1      34      35      45      44
      35       1      35      36      46      45
      36       1      36      37      47      46
      37       1      37      38      48      47
      38       1      38      39      49      48
      39       1      39      40      50      49
      40       1      40      31      41      50
      41       1      41      42      52      51
      42       1      42      43      53      52
      43       1      43      44      54      53
      44       1      44      45      55      54
      45       1      45      46      56      55
      46       1      46      47      57      56
      47       1      47      48      58      57
      48       1      48      49      59      58
      49       1      49      50      60      59
      50       1      50      41      51      60
      51       1      51      52      62      61
      52       1      52      53      63      62
      53       1      53      54      64      63
      54       1      54      55      65      64
      55       1      55      56      66      65
      56       1      56      57      67      66
      57       1      57      58      68      67
      58       1      58      59      69      68
      59       1      59      60      70      69
      60       1      60      51      61      70
      61       1      61      62      72      71
      62       1      62      63      73      72
      63       1      63      64      74      73
      64       1      64      65      75      74
      65       1      65      66      76      75
      66       1      66      67      77      76
      67       1      67      68      78      77
      68       1      68      69      79      78
      69       1      69      70      80      79
      70       1      70      61      71      80
*SET_NODE_LIST
$ ALL_NODES: every node (initial velocity)
$#     sid       da1       da2       da3       da4    solver
         1       0.0       0.0       0.0       0.0
         1         2         3         4         5         6         7         8
         9        10        11        12        13        14        15        16
        17        18        19        20        21        22        23        24
        25        26        27        28        29        30        31        32
        33        34        35        36        37        38        39        40
        41        42        43        44        45        46        47        48
        49        50        51        52        53        54        55        56
        57        58        59        60        61        62        63        64
        65        66        67        68        69        70        71        72
        73        74        75        76        77        78        79        80
        81        82
*SET_NODE_LIST
$ ENGINE: rings at the engine mount
$#     sid       da1       da2       da3       da4    solver
         2       0.0       0.0       0.0       0.0
         1         2         3         4         5         6         7         8
         9        10
*SET_NODE_LIST
$ BODY: rear rings
$#     sid       da1       da2       da3       da4    solver
         3       0.0       0.0       0.0       0.0
        71        72        73        74        75        76        77        78
        79        80
*SET_NODE_LIST
$ WALL: the members' nodes outside the rigid bodies + the rigid bodies' main nodes
$#     sid       da1       da2       da3       da4    solver
         6       0.0       0.0       0.0       0.0
        11        12        13        14        15        16        17        18
        19        20        21        22        23        24        25        26
        27        28        29        30        31        32        33        34
        35        36        37        38        39        40        41        42
        43        44        45        46        47        48        49        50
        51        52        53        54        55        56        57        58
        59        60        61        62        63        64        65        66
        67        68        69        70        81        82
*SET_PART_LIST
$ CONTACT: the members and the bumper plate (the self-contact)
$#     sid       da1       da2       da3       da4    solver
         5       0.0       0.0       0.0       0.0
         1
*SET_PART_LIST
$ k1p: the part of its cross section 1
$#     sid       da1       da2       da3       da4    solver
        11       0.0       0.0       0.0       0.0
         1
*DATABASE_CROSS_SECTION_PLANE_ID
$#    csid                                                               title
         1k1p section force (rear element row)
$#    psid       xct       yct       zct       xch       ych       zch    radius
        11     326.0       0.0     350.0     426.0       0.0     350.0       0.0
$#    xhev      yhev      zhev      lenl      lenm        id     itype
     326.0     100.0     350.0       0.0       0.0         0         0
*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA
$ engine: rigid, its CG node + the engine-mount rings (mass, box inertia)
$#     pid       cid      nsid     pnode      iprt    drflag    rrflag
         2         0         2        81         0         0         0
$#     cmo      con1      con2
       1.0         5         7
$#      xc        yc        zc        tm      ircs    nodeid
       1.0       0.0     350.0 205.13953         0         0
$#     ixx       ixy       ixz       iyy       iyz       izz
 14521539.       0.0       0.0 12300484.       0.0 14521056.
$#     vtx       vty       vtz       vrx       vry       vrz
     -10.0       0.0       0.0       0.0       0.0       0.0
*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA
$ body: rigid, its CG node + the rear rings (mass, box inertia)
$#     pid       cid      nsid     pnode      iprt    drflag    rrflag
         3         0         3        82         0         0         0
$#     cmo      con1      con2
       1.0         5         7
$#      xc        yc        zc        tm      ircs    nodeid
     351.0       0.0     350.0 818.18606         0         0
$#     ixx       ixy       ixz       iyy       iyz       izz
 3.122e+08       0.0       0.0 7.287e+08       0.0 8.105e+08
$#     vtx       vty       vtz       vrx       vry       vrz
     -10.0       0.0       0.0       0.0       0.0       0.0
$ lumped masses: engine 205 kg, body 818.047 kg, in the TM of their rigid bodies
*INITIAL_VELOCITY
$#    nsid    nsidex     boxid    irigid      icid
         1         0         0         0         0
$#      vx        vy        vz       vxr       vyr       vzr
     -10.0       0.0       0.0       0.0       0.0       0.0
*RIGIDWALL_PLANAR_ID
$ slaves: the members' nodes outside the rigid bodies and the rigid bodies' main nodes (the
$ engine, body and bumper reference nodes: the bumper and the engine stop at the wall)
$#      id                                                                   title
         1rigid wall x = 0, normal +x
$#    nsid    nsidex     boxid    offset     birth     death     rwksf
         6         0         0       0.0       0.0     1e+20       1.0
$#      xt        yt        zt        xh        yh        zh      fric      wvel
       0.0       0.0       0.0       1.0       0.0       0.0       0.2       0.0
*CONTACT_AUTOMATIC_SINGLE_SURFACE_ID
$#     cid                                                                 heading
         1members and bumper self contact
$#    ssid      msid     sstyp     mstyp    sboxid    mboxid       spr       mpr
         5         0         2         0         0         0         0         0
$#      fs        fd        dc        vc       vdc    penchk        bt        dt
       0.2       0.2       0.0       0.0      20.0         0       0.0     1e+20
$#     sfs       sfm       sst       mst      sfst      sfmt       fsf       vsf
       1.0       1.0       0.0       0.0       1.0       1.0       1.0       1.0
*END
