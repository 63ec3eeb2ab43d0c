*KEYWORD
$ aems {{aems_version}} -- LS-DYNA / OpenRadioss keyword deck of the designed front structure
{{provenance}}$ Units: {{units_name}} ({{units_description}})
$ Template: templates/lsdyna/main.k (control cards and output requests; edit a copy and
$ pass it with aems export --templates DIR). Mesh and design data come from aems.
{{mass_balance}}*TITLE
{{title}}
*CONTROL_UNITS
$#  length      time      mass      temp
{{units_length}}{{units_time}}{{units_mass}}         K
*CONTROL_TERMINATION
$#  endtim    endcyc     dtmin    endeng    endmas
{{t_end}}         0       0.0       0.0       0.0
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
{{dt_history}}         1         0         1
*DATABASE_MATSUM
$#      dt    binary      lcur     ioopt
{{dt_history}}         1         0         1
*DATABASE_RWFORC
$#      dt    binary      lcur     ioopt
{{dt_history}}         1         0         1
*DATABASE_NODOUT
$#      dt    binary      lcur     ioopt
{{dt_history}}         1         0         1
*DATABASE_SECFORC
$ member section forces (*DATABASE_CROSS_SECTION_PLANE_ID, section id = part id)
$#      dt    binary      lcur     ioopt
{{dt_history}}         1         0         1
*DATABASE_RBDOUT
$#      dt    binary      lcur     ioopt
{{dt_history}}         1         0         1
*DATABASE_RCFORC
$#      dt    binary      lcur     ioopt
{{dt_history}}         1         0         1
*DATABASE_HISTORY_NODE
$ engine CG, body CG, bumper reference (aems fe reads them in this order)
$#     id1       id2       id3
{{engine_node}}{{body_node}}{{bumper_node}}
*DATABASE_BINARY_D3PLOT
$#      dt      lcdt      beam     npltc    psetid
{{dt_plot}}         0         0         0         0
{{materials}}{{parts}}{{nodes}}{{elements}}{{sets}}{{cross_sections}}{{constraints}}{{masses}}*INITIAL_VELOCITY
$#    nsid    nsidex     boxid    irigid      icid
{{all_nodes_set}}         0         0         0         0
$#      vx        vy        vz       vxr       vyr       vzr
{{vx}}       0.0       0.0       0.0       0.0       0.0
*RIGIDWALL_PLANAR_ID
$ slaves: the members' nodes outside the rigid bodies and the rigid bodies' main nodes (the
$ engine, body and bumper reference nodes: the bumper and the engine stop at the wall)
$#      id                                                                   title
{{wall_id}}rigid wall x = 0, normal +x
$#    nsid    nsidex     boxid    offset     birth     death     rwksf
{{wall_nodes_set}}         0         0       0.0       0.0     1e+20       1.0
$#      xt        yt        zt        xh        yh        zh      fric      wvel
       0.0       0.0       0.0{{wall_normal_head}}       0.0       0.0{{wall_friction}}       0.0
*CONTACT_AUTOMATIC_SINGLE_SURFACE_ID
$#     cid                                                                 heading
{{contact_id}}members and bumper self contact
$#    ssid      msid     sstyp     mstyp    sboxid    mboxid       spr       mpr
{{member_parts_set}}         0         2         0         0         0         0         0
$#      fs        fd        dc        vc       vdc    penchk        bt        dt
{{wall_friction}}{{wall_friction}}       0.0       0.0      20.0         0       0.0     1e+20
$#     sfs       sfm       sst       mst      sfst      sfmt       fsf       vsf
       1.0       1.0       0.0       0.0       1.0       1.0       1.0       1.0
*END
