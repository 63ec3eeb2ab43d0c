<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's validation case: LMS data of Table 4 (V0 10 m/s, m1 820 kg, rho 0.25,
     Lc 0.35/0.75 m, p 0.01/0.02, q 0.015/0.025, s 3/3, gamma 1.2, r 1.6) and the FE design
     of Table 5 (b 90 mm, h 150 mm, t 1.5/1.2/1.0/1.0 mm, Sy 180 MPa, E 210 GPa, C 1).
     `aems run` without a file runs exactly this case. -->
<aems-design version="1">
  <title>Paper validation case (Tables 4 and 5)</title>
  <vehicle>
    <m1 unit="kg" a0="1" a1="1" a2="1" a3="1" a4="1" a5="1" a6="1" a7="1" a8="1" a9="1" a10="1" a11="1" a12="1" a13="1" a14="1" a15="1" a16="1" a17="1" a18="1" a19="1" a20="1" a21="1" a22="1" a23="1" a24="1" a25="1" a26="1" a27="1" a28="1" a29="1" a30="1" a31="1" a32="1" a33="1" a34="1" a35="1" a36="1" a37="1" a38="1" a39="1" a40="1" a41="1" a42="1" a43="1" a44="1" a45="1" a46="1" a47="1" a48="1" a49="1" a50="1" a51="1" a52="1" a53="1" a54="1" a55="1" a56="1" a57="1" a58="1" a59="1" a60="1" a61="1" a62="1" a63="1" a64="1">820</m1>
    <rho>0.25</rho>
    <v0 unit="m/s">10</v0>
  </vehicle>
  <springs>
    <k1><lc unit="m">0.35</lc><p>0.01</p><q>0.015</q><s>3</s></k1>
    <k2><lc unit="m">0.75</lc><p>0.02</p><q>0.025</q><s>3</s></k2>
  </springs>
  <energy>
    <r>1.6</r>
    <gamma>1.2</gamma>
  </energy>
  <simulation>
    <restitution>0.5</restitution>
    <v-lock unit="m/s">1e-5</v-lock>
    <t-end unit="s">0.2</t-end>
    <rtol>1e-10</rtol>
  </simulation>
  <columns>
    <material name="steel">
      <yield unit="MPa">180</yield>
      <ultimate unit="MPa">300</ultimate>
      <modulus unit="GPa">210</modulus>
      <poisson>0.3</poisson>
      <density unit="kg/m3">7850</density>
    </material>
    <section>thin</section>
    <axis>strong</axis>
    <end-condition>1</end-condition>
    <hardening>1</hardening>
    <matching-tolerance unit="%">1</matching-tolerance>
    <gauge rounding="nearest"><step unit="mm">0.05</step></gauge>
    <member name="k1p" region="1"><b unit="mm">90</b><h unit="mm">150</h><t unit="mm">1.5</t></member>
    <member name="k1ppp" region="1"><b unit="mm">90</b><h unit="mm">150</h><t unit="mm">1.2</t></member>
    <member name="k2p" region="2"><b unit="mm">90</b><h unit="mm">150</h><t unit="mm">1.0</t></member>
    <member name="k2pp" region="2"><b unit="mm">90</b><h unit="mm">150</h><t unit="mm">1.0</t></member>
  </columns>
  <export>
    <layout>front-half</layout>
    <formats>all</formats>
    <element-size unit="mm">10</element-size>
    <units>default</units>
    <wall-gap unit="mm">1</wall-gap>
  </export>
  <output>
    <history-interval unit="ms">0.1</history-interval>
  </output>
</aems-design>
