<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <!-- paper vehicle limits: 60 mph, accel 3.3 ft/s^2, decel 15 ft/s^2; seed 1 -->
    <vType id="paper_car" vClass="passenger" maxSpeed="26.82" accel="1.006" decel="4.572" length="5.0" minGap="2.5" sigma="0.5"/>
    <route id="bottom0_to_bottom1" edges="bottom0A0 A0B0 B0bottom1"/>
    <route id="bottom0_to_left0" edges="bottom0A0 A0left0"/>
    <route id="bottom0_to_left1" edges="bottom0A0 A0A1 A1left1"/>
    <route id="bottom0_to_right0" edges="bottom0A0 A0B0 B0right0"/>
    <route id="bottom0_to_right1" edges="bottom0A0 A0A1 A1B1 B1right1"/>
    <route id="bottom0_to_top0" edges="bottom0A0 A0A1 A1top0"/>
    <route id="bottom0_to_top1" edges="bottom0A0 A0A1 A1B1 B1top1"/>
    <route id="bottom1_to_bottom0" edges="bottom1B0 B0A0 A0bottom0"/>
    <route id="bottom1_to_left0" edges="bottom1B0 B0A0 A0left0"/>
    <route id="bottom1_to_left1" edges="bottom1B0 B0A0 A0A1 A1left1"/>
    <route id="bottom1_to_right0" edges="bottom1B0 B0right0"/>
    <route id="bottom1_to_right1" edges="bottom1B0 B0B1 B1right1"/>
    <route id="bottom1_to_top0" edges="bottom1B0 B0A0 A0A1 A1top0"/>
    <route id="bottom1_to_top1" edges="bottom1B0 B0B1 B1top1"/>
    <route id="left0_to_bottom0" edges="left0A0 A0bottom0"/>
    <route id="left0_to_bottom1" edges="left0A0 A0B0 B0bottom1"/>
    <route id="left0_to_left1" edges="left0A0 A0A1 A1left1"/>
    <route id="left0_to_right0" edges="left0A0 A0B0 B0right0"/>
    <route id="left0_to_right1" edges="left0A0 A0A1 A1B1 B1right1"/>
    <route id="left0_to_top0" edges="left0A0 A0A1 A1top0"/>
    <route id="left0_to_top1" edges="left0A0 A0A1 A1B1 B1top1"/>
    <route id="left1_to_bottom0" edges="left1A1 A1A0 A0bottom0"/>
    <route id="left1_to_bottom1" edges="left1A1 A1A0 A0B0 B0bottom1"/>
    <route id="left1_to_left0" edges="left1A1 A1A0 A0left0"/>
    <route id="left1_to_right0" edges="left1A1 A1A0 A0B0 B0right0"/>
    <route id="left1_to_right1" edges="left1A1 A1B1 B1right1"/>
    <route id="left1_to_top0" edges="left1A1 A1top0"/>
    <route id="left1_to_top1" edges="left1A1 A1B1 B1top1"/>
    <route id="right0_to_bottom0" edges="right0B0 B0A0 A0bottom0"/>
    <route id="right0_to_bottom1" edges="right0B0 B0bottom1"/>
    <route id="right0_to_left0" edges="right0B0 B0A0 A0left0"/>
    <route id="right0_to_left1" edges="right0B0 B0A0 A0A1 A1left1"/>
    <route id="right0_to_right1" edges="right0B0 B0B1 B1right1"/>
    <route id="right0_to_top0" edges="right0B0 B0A0 A0A1 A1top0"/>
    <route id="right0_to_top1" edges="right0B0 B0B1 B1top1"/>
    <route id="right1_to_bottom0" edges="right1B1 B1A1 A1A0 A0bottom0"/>
    <route id="right1_to_bottom1" edges="right1B1 B1B0 B0bottom1"/>
    <route id="right1_to_left0" edges="right1B1 B1A1 A1A0 A0left0"/>
    <route id="right1_to_left1" edges="right1B1 B1A1 A1left1"/>
    <route id="right1_to_right0" edges="right1B1 B1B0 B0right0"/>
    <route id="right1_to_top0" edges="right1B1 B1A1 A1top0"/>
    <route id="right1_to_top1" edges="right1B1 B1top1"/>
    <route id="top0_to_bottom0" edges="top0A1 A1A0 A0bottom0"/>
    <route id="top0_to_bottom1" edges="top0A1 A1A0 A0B0 B0bottom1"/>
    <route id="top0_to_left0" edges="top0A1 A1A0 A0left0"/>
    <route id="top0_to_left1" edges="top0A1 A1left1"/>
    <route id="top0_to_right0" edges="top0A1 A1A0 A0B0 B0right0"/>
    <route id="top0_to_right1" edges="top0A1 A1B1 B1right1"/>
    <route id="top0_to_top1" edges="top0A1 A1B1 B1top1"/>
    <route id="top1_to_bottom0" edges="top1B1 B1A1 A1A0 A0bottom0"/>
    <route id="top1_to_bottom1" edges="top1B1 B1B0 B0bottom1"/>
    <route id="top1_to_left0" edges="top1B1 B1A1 A1A0 A0left0"/>
    <route id="top1_to_left1" edges="top1B1 B1A1 A1left1"/>
    <route id="top1_to_right0" edges="top1B1 B1B0 B0right0"/>
    <route id="top1_to_right1" edges="top1B1 B1right1"/>
    <route id="top1_to_top0" edges="top1B1 B1A1 A1top0"/>
    <vehicle id="v0" type="paper_car" route="bottom1_to_left1" depart="0.3" departLane="best" departSpeed="max"/>
    <vehicle id="v1" type="paper_car" route="left0_to_bottom1" depart="4.9" departLane="best" departSpeed="max"/>
    <vehicle id="v2" type="paper_car" route="right1_to_right0" depart="8.3" departLane="best" departSpeed="max"/>
    <vehicle id="v3" type="paper_car" route="left1_to_right1" depart="9.0" departLane="best" departSpeed="max"/>
    <vehicle id="v4" type="paper_car" route="left0_to_right1" depart="10.7" departLane="best" departSpeed="max"/>
    <vehicle id="v5" type="paper_car" route="left1_to_top0" depart="12.1" departLane="best" departSpeed="max"/>
    <vehicle id="v6" type="paper_car" route="bottom0_to_left0" depart="14.6" departLane="best" departSpeed="max"/>
    <vehicle id="v7" type="paper_car" route="left1_to_bottom0" depart="18.4" departLane="best" departSpeed="max"/>
    <vehicle id="v8" type="paper_car" route="left1_to_left0" depart="18.6" departLane="best" departSpeed="max"/>
    <vehicle id="v9" type="paper_car" route="bottom1_to_right0" depart="18.7" departLane="best" departSpeed="max"/>
    <vehicle id="v10" type="paper_car" route="bottom0_to_top1" depart="23.0" departLane="best" departSpeed="max"/>
    <vehicle id="v11" type="paper_car" route="top1_to_bottom1" depart="24.4" departLane="best" departSpeed="max"/>
    <vehicle id="v12" type="paper_car" route="right0_to_bottom0" depart="27.8" departLane="best" departSpeed="max"/>
    <vehicle id="v13" type="paper_car" route="bottom1_to_right1" depart="27.8" departLane="best" departSpeed="max"/>
    <vehicle id="v14" type="paper_car" route="right0_to_top0" depart="29.2" departLane="best" departSpeed="max"/>
    <vehicle id="v15" type="paper_car" route="top0_to_left1" depart="32.3" departLane="best" departSpeed="max"/>
    <vehicle id="v16" type="paper_car" route="bottom0_to_left0" depart="32.9" departLane="best" departSpeed="max"/>
    <vehicle id="v17" type="paper_car" route="bottom0_to_left0" depart="39.9" departLane="best" departSpeed="max"/>
    <vehicle id="v18" type="paper_car" route="bottom1_to_left0" depart="45.5" departLane="best" departSpeed="max"/>
    <vehicle id="v19" type="paper_car" route="right1_to_top0" depart="45.5" departLane="best" departSpeed="max"/>
    <vehicle id="v20" type="paper_car" route="bottom1_to_left0" depart="45.6" departLane="best" departSpeed="max"/>
    <vehicle id="v21" type="paper_car" route="right1_to_right0" depart="47.5" departLane="best" departSpeed="max"/>
    <vehicle id="v22" type="paper_car" route="right1_to_left0" depart="54.2" departLane="best" departSpeed="max"/>
    <vehicle id="v23" type="paper_car" route="right0_to_left0" depart="55.3" departLane="best" departSpeed="max"/>
    <vehicle id="v24" type="paper_car" route="bottom1_to_top0" depart="55.9" departLane="best" departSpeed="max"/>
    <vehicle id="v25" type="paper_car" route="top1_to_right1" depart="57.2" departLane="best" departSpeed="max"/>
    <vehicle id="v26" type="paper_car" route="top0_to_left0" depart="57.3" departLane="best" departSpeed="max"/>
    <vehicle id="v27" type="paper_car" route="right0_to_bottom0" depart="57.9" departLane="best" departSpeed="max"/>
    <vehicle id="v28" type="paper_car" route="bottom1_to_top0" depart="59.3" departLane="best" departSpeed="max"/>
    <vehicle id="v29" type="paper_car" route="right1_to_bottom1" depart="60.9" departLane="best" departSpeed="max"/>
    <vehicle id="v30" type="paper_car" route="left1_to_bottom1" depart="61.6" departLane="best" departSpeed="max"/>
    <vehicle id="v31" type="paper_car" route="right0_to_right1" depart="62.2" departLane="best" departSpeed="max"/>
    <vehicle id="v32" type="paper_car" route="left0_to_right0" depart="62.8" departLane="best" departSpeed="max"/>
    <vehicle id="v33" type="paper_car" route="right1_to_bottom0" depart="64.3" departLane="best" departSpeed="max"/>
    <vehicle id="v34" type="paper_car" route="bottom0_to_right0" depart="65.1" departLane="best" departSpeed="max"/>
    <vehicle id="v35" type="paper_car" route="left0_to_left1" depart="65.1" departLane="best" departSpeed="max"/>
    <vehicle id="v36" type="paper_car" route="top1_to_right1" depart="69.5" departLane="best" departSpeed="max"/>
    <vehicle id="v37" type="paper_car" route="top1_to_bottom0" depart="71.5" departLane="best" departSpeed="max"/>
    <vehicle id="v38" type="paper_car" route="left0_to_right0" depart="73.9" departLane="best" departSpeed="max"/>
    <vehicle id="v39" type="paper_car" route="top0_to_top1" depart="74.4" departLane="best" departSpeed="max"/>
    <vehicle id="v40" type="paper_car" route="left0_to_right0" depart="86.2" departLane="best" departSpeed="max"/>
    <vehicle id="v41" type="paper_car" route="top1_to_left1" depart="90.9" departLane="best" departSpeed="max"/>
    <vehicle id="v42" type="paper_car" route="right1_to_top1" depart="91.2" departLane="best" departSpeed="max"/>
    <vehicle id="v43" type="paper_car" route="left1_to_left0" depart="92.2" departLane="best" departSpeed="max"/>
    <vehicle id="v44" type="paper_car" route="left0_to_bottom0" depart="95.2" departLane="best" departSpeed="max"/>
    <vehicle id="v45" type="paper_car" route="bottom0_to_bottom1" depart="98.2" departLane="best" departSpeed="max"/>
    <vehicle id="v46" type="paper_car" route="top1_to_bottom0" depart="104.8" departLane="best" departSpeed="max"/>
    <vehicle id="v47" type="paper_car" route="bottom0_to_left1" depart="106.2" departLane="best" departSpeed="max"/>
    <vehicle id="v48" type="paper_car" route="top0_to_left1" depart="110.4" departLane="best" departSpeed="max"/>
    <vehicle id="v49" type="paper_car" route="top1_to_right0" depart="113.1" departLane="best" departSpeed="max"/>
    <vehicle id="v50" type="paper_car" route="right0_to_left1" depart="113.9" departLane="best" departSpeed="max"/>
    <vehicle id="v51" type="paper_car" route="bottom1_to_left1" depart="116.1" departLane="best" departSpeed="max"/>
    <vehicle id="v52" type="paper_car" route="top0_to_top1" depart="121.2" departLane="best" departSpeed="max"/>
    <vehicle id="v53" type="paper_car" route="top1_to_right1" depart="125.7" departLane="best" departSpeed="max"/>
    <vehicle id="v54" type="paper_car" route="right1_to_right0" depart="127.4" departLane="best" departSpeed="max"/>
    <vehicle id="v55" type="paper_car" route="right0_to_bottom0" depart="129.5" departLane="best" departSpeed="max"/>
    <vehicle id="v56" type="paper_car" route="left1_to_bottom0" depart="129.6" departLane="best" departSpeed="max"/>
    <vehicle id="v57" type="paper_car" route="left0_to_top0" depart="130.3" departLane="best" departSpeed="max"/>
    <vehicle id="v58" type="paper_car" route="bottom1_to_right1" depart="134.1" departLane="best" departSpeed="max"/>
    <vehicle id="v59" type="paper_car" route="right1_to_left0" depart="135.4" departLane="best" departSpeed="max"/>
    <vehicle id="v60" type="paper_car" route="left1_to_right0" depart="135.8" departLane="best" departSpeed="max"/>
    <vehicle id="v61" type="paper_car" route="bottom1_to_right0" depart="137.8" departLane="best" departSpeed="max"/>
    <vehicle id="v62" type="paper_car" route="bottom0_to_top0" depart="140.7" departLane="best" departSpeed="max"/>
    <vehicle id="v63" type="paper_car" route="right1_to_left0" depart="143.4" departLane="best" departSpeed="max"/>
    <vehicle id="v64" type="paper_car" route="left0_to_left1" depart="144.5" departLane="best" departSpeed="max"/>
    <vehicle id="v65" type="paper_car" route="left1_to_top1" depart="145.9" departLane="best" departSpeed="max"/>
    <vehicle id="v66" type="paper_car" route="left0_to_right1" depart="147.6" departLane="best" departSpeed="max"/>
    <vehicle id="v67" type="paper_car" route="top0_to_top1" depart="151.2" departLane="best" departSpeed="max"/>
    <vehicle id="v68" type="paper_car" route="top1_to_bottom1" depart="153.0" departLane="best" departSpeed="max"/>
    <vehicle id="v69" type="paper_car" route="bottom0_to_left0" depart="154.2" departLane="best" departSpeed="max"/>
    <vehicle id="v70" type="paper_car" route="bottom1_to_right1" depart="155.8" departLane="best" departSpeed="max"/>
    <vehicle id="v71" type="paper_car" route="left0_to_right1" depart="155.8" departLane="best" departSpeed="max"/>
    <vehicle id="v72" type="paper_car" route="top1_to_top0" depart="156.0" departLane="best" departSpeed="max"/>
    <vehicle id="v73" type="paper_car" route="top0_to_bottom1" depart="158.9" departLane="best" departSpeed="max"/>
    <vehicle id="v74" type="paper_car" route="left0_to_right1" depart="168.7" departLane="best" departSpeed="max"/>
    <vehicle id="v75" type="paper_car" route="bottom1_to_right1" depart="170.8" departLane="best" departSpeed="max"/>
    <vehicle id="v76" type="paper_car" route="right1_to_left0" depart="172.0" departLane="best" departSpeed="max"/>
    <vehicle id="v77" type="paper_car" route="top0_to_right0" depart="172.5" departLane="best" departSpeed="max"/>
    <vehicle id="v78" type="paper_car" route="top1_to_left1" depart="174.2" departLane="best" departSpeed="max"/>
    <vehicle id="v79" type="paper_car" route="left0_to_top0" depart="183.8" departLane="best" departSpeed="max"/>
    <vehicle id="v80" type="paper_car" route="top1_to_bottom0" depart="187.3" departLane="best" departSpeed="max"/>
    <vehicle id="v81" type="paper_car" route="right1_to_left1" depart="189.2" departLane="best" departSpeed="max"/>
    <vehicle id="v82" type="paper_car" route="left1_to_top1" depart="193.9" departLane="best" departSpeed="max"/>
    <vehicle id="v83" type="paper_car" route="top1_to_top0" depart="194.6" departLane="best" departSpeed="max"/>
    <vehicle id="v84" type="paper_car" route="bottom1_to_top1" depart="196.3" departLane="best" departSpeed="max"/>
    <vehicle id="v85" type="paper_car" route="right1_to_top0" depart="203.6" departLane="best" departSpeed="max"/>
    <vehicle id="v86" type="paper_car" route="bottom0_to_right1" depart="205.7" departLane="best" departSpeed="max"/>
    <vehicle id="v87" type="paper_car" route="bottom1_to_left1" depart="207.1" departLane="best" departSpeed="max"/>
    <vehicle id="v88" type="paper_car" route="top1_to_left0" depart="207.9" departLane="best" departSpeed="max"/>
    <vehicle id="v89" type="paper_car" route="bottom1_to_right1" depart="209.8" departLane="best" departSpeed="max"/>
    <vehicle id="v90" type="paper_car" route="top0_to_bottom0" depart="217.4" departLane="best" departSpeed="max"/>
    <vehicle id="v91" type="paper_car" route="right0_to_top0" depart="217.4" departLane="best" departSpeed="max"/>
    <vehicle id="v92" type="paper_car" route="top0_to_right1" depart="221.1" departLane="best" departSpeed="max"/>
    <vehicle id="v93" type="paper_car" route="left0_to_top1" depart="225.2" departLane="best" departSpeed="max"/>
    <vehicle id="v94" type="paper_car" route="left0_to_top0" depart="230.4" departLane="best" departSpeed="max"/>
    <vehicle id="v95" type="paper_car" route="left0_to_left1" depart="233.6" departLane="best" departSpeed="max"/>
    <vehicle id="v96" type="paper_car" route="top0_to_top1" depart="237.6" departLane="best" departSpeed="max"/>
    <vehicle id="v97" type="paper_car" route="right0_to_top0" depart="239.4" departLane="best" departSpeed="max"/>
    <vehicle id="v98" type="paper_car" route="top1_to_right0" depart="241.3" departLane="best" departSpeed="max"/>
    <vehicle id="v99" type="paper_car" route="top1_to_bottom0" depart="242.7" departLane="best" departSpeed="max"/>
    <vehicle id="v100" type="paper_car" route="bottom1_to_bottom0" depart="242.8" departLane="best" departSpeed="max"/>
    <vehicle id="v101" type="paper_car" route="right0_to_left0" depart="247.7" departLane="best" departSpeed="max"/>
    <vehicle id="v102" type="paper_car" route="bottom0_to_top0" depart="249.7" departLane="best" departSpeed="max"/>
    <vehicle id="v103" type="paper_car" route="bottom0_to_left1" depart="250.3" departLane="best" departSpeed="max"/>
    <vehicle id="v104" type="paper_car" route="bottom0_to_right1" depart="252.0" departLane="best" departSpeed="max"/>
    <vehicle id="v105" type="paper_car" route="top0_to_top1" depart="253.5" departLane="best" departSpeed="max"/>
    <vehicle id="v106" type="paper_car" route="top0_to_left0" depart="254.6" departLane="best" departSpeed="max"/>
    <vehicle id="v107" type="paper_car" route="top0_to_right0" depart="255.6" departLane="best" departSpeed="max"/>
    <vehicle id="v108" type="paper_car" route="left0_to_top0" depart="257.5" departLane="best" departSpeed="max"/>
    <vehicle id="v109" type="paper_car" route="right0_to_top1" depart="259.8" departLane="best" departSpeed="max"/>
    <vehicle id="v110" type="paper_car" route="top0_to_bottom1" depart="262.1" departLane="best" departSpeed="max"/>
    <vehicle id="v111" type="paper_car" route="left1_to_bottom0" depart="263.6" departLane="best" departSpeed="max"/>
    <vehicle id="v112" type="paper_car" route="right0_to_left1" depart="263.6" departLane="best" departSpeed="max"/>
    <vehicle id="v113" type="paper_car" route="bottom1_to_top0" depart="264.3" departLane="best" departSpeed="max"/>
    <vehicle id="v114" type="paper_car" route="bottom0_to_right1" depart="264.7" departLane="best" departSpeed="max"/>
    <vehicle id="v115" type="paper_car" route="left0_to_bottom0" depart="266.8" departLane="best" departSpeed="max"/>
    <vehicle id="v116" type="paper_car" route="top1_to_bottom0" depart="271.6" departLane="best" departSpeed="max"/>
    <vehicle id="v117" type="paper_car" route="right0_to_left1" depart="275.4" departLane="best" departSpeed="max"/>
    <vehicle id="v118" type="paper_car" route="top1_to_left0" depart="279.2" departLane="best" departSpeed="max"/>
    <vehicle id="v119" type="paper_car" route="left1_to_right1" depart="283.3" departLane="best" departSpeed="max"/>
    <vehicle id="v120" type="paper_car" route="left0_to_bottom1" depart="284.0" departLane="best" departSpeed="max"/>
    <vehicle id="v121" type="paper_car" route="top0_to_left0" depart="288.4" departLane="best" departSpeed="max"/>
    <vehicle id="v122" type="paper_car" route="top0_to_right0" depart="291.1" departLane="best" departSpeed="max"/>
    <vehicle id="v123" type="paper_car" route="bottom0_to_bottom1" depart="291.3" departLane="best" departSpeed="max"/>
    <vehicle id="v124" type="paper_car" route="right1_to_left0" depart="291.4" departLane="best" departSpeed="max"/>
    <vehicle id="v125" type="paper_car" route="bottom0_to_top0" depart="291.4" departLane="best" departSpeed="max"/>
    <vehicle id="v126" type="paper_car" route="bottom0_to_top1" depart="294.8" departLane="best" departSpeed="max"/>
    <vehicle id="v127" type="paper_car" route="top1_to_bottom0" depart="295.5" departLane="best" departSpeed="max"/>
    <vehicle id="v128" type="paper_car" route="bottom0_to_left1" depart="295.8" departLane="best" departSpeed="max"/>
    <vehicle id="v129" type="paper_car" route="bottom1_to_top1" depart="298.1" departLane="best" departSpeed="max"/>
    <vehicle id="v130" type="paper_car" route="top1_to_top0" depart="299.1" departLane="best" departSpeed="max"/>
    <vehicle id="v131" type="paper_car" route="left1_to_left0" depart="299.3" departLane="best" departSpeed="max"/>
    <vehicle id="v132" type="paper_car" route="bottom0_to_top1" depart="299.7" departLane="best" departSpeed="max"/>
</routes>
