<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="367.71,354.48" convBoundary="0.00,0.00,2045.74,1139.90" origBoundary="-367.71,-354.48,1678.03,785.42" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" speed="6.72" length="9.45" shape="384.85,367.25 382.40,367.55 380.59,368.62 379.42,370.48 378.89,373.11"/>
    </edge>
    <edge id=":A_1" function="internal">
        <lane id=":A_1_0" index="0" speed="20.12" length="14.66" shape="384.85,367.25 370.31,367.37"/>
        <lane id=":A_1_1" index="1" speed="20.12" length="14.66" shape="384.96,364.05 370.17,364.17"/>
    </edge>
    <edge id=":A_3" function="internal">
        <lane id=":A_3_0" index="0" speed="9.41" length="3.88" shape="384.96,364.05 381.23,362.99"/>
    </edge>
    <edge id=":A_14" function="internal">
        <lane id=":A_14_0" index="0" speed="9.41" length="15.57" shape="381.23,362.99 378.56,360.08 376.95,355.34 376.40,348.75"/>
    </edge>
    <edge id=":A_4" function="internal">
        <lane id=":A_4_0" index="0" speed="7.43" length="11.74" shape="379.60,348.74 379.96,352.57 381.01,355.33 382.74,357.03 385.17,357.66"/>
    </edge>
    <edge id=":A_5" function="internal">
        <lane id=":A_5_0" index="0" speed="15.65" length="24.38" shape="379.60,348.74 378.89,373.11"/>
    </edge>
    <edge id=":A_6" function="internal">
        <lane id=":A_6_0" index="0" speed="9.59" length="7.52" shape="379.60,348.74 379.03,355.33 378.71,356.18"/>
    </edge>
    <edge id=":A_15" function="internal">
        <lane id=":A_15_0" index="0" speed="9.59" length="12.65" shape="378.71,356.18 377.26,360.10 374.31,363.05 370.17,364.17"/>
    </edge>
    <edge id=":A_7" function="internal">
        <lane id=":A_7_0" index="0" speed="6.90" length="9.97" shape="369.75,354.58 372.66,354.10 374.74,352.97 375.99,351.19 376.40,348.75"/>
    </edge>
    <edge id=":A_8" function="internal">
        <lane id=":A_8_0" index="0" speed="20.12" length="15.72" shape="369.75,354.58 374.37,354.88 377.46,355.89 380.55,357.02 385.17,357.66"/>
        <lane id=":A_8_1" index="1" speed="20.12" length="15.72" shape="369.89,357.78 374.43,358.08 377.48,359.09 380.52,360.22 385.07,360.86"/>
    </edge>
    <edge id=":A_10" function="internal">
        <lane id=":A_10_0" index="0" speed="8.49" length="4.25" shape="370.03,360.97 374.23,361.57"/>
    </edge>
    <edge id=":A_16" function="internal">
        <lane id=":A_16_0" index="0" speed="8.49" length="13.26" shape="374.23,361.57 377.11,363.79 378.66,367.64 378.89,373.11"/>
    </edge>
    <edge id=":A_11" function="internal">
        <lane id=":A_11_0" index="0" speed="6.27" length="9.04" shape="375.70,372.89 375.51,370.38 374.55,368.62 372.82,367.62 370.31,367.37"/>
    </edge>
    <edge id=":A_12" function="internal">
        <lane id=":A_12_0" index="0" speed="15.65" length="24.15" shape="375.70,372.89 376.40,348.75"/>
    </edge>
    <edge id=":A_13" function="internal">
        <lane id=":A_13_0" index="0" speed="8.85" length="5.14" shape="375.70,372.89 376.55,367.82"/>
    </edge>
    <edge id=":A_17" function="internal">
        <lane id=":A_17_0" index="0" speed="8.85" length="11.96" shape="376.55,367.82 376.60,367.52 378.47,363.72 381.29,361.50 385.07,360.86"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="6.82" length="9.11" shape="682.18,376.34 679.85,376.94 678.18,378.17 677.16,380.03 676.80,382.52"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="20.12" length="13.79" shape="682.18,376.34 678.04,376.76 675.20,376.95 672.35,376.94 668.19,376.81"/>
        <lane id=":B_1_1" index="1" speed="20.12" length="13.79" shape="681.84,373.16 677.83,373.57 675.08,373.74 672.32,373.74 668.30,373.61"/>
    </edge>
    <edge id=":B_3" function="internal">
        <lane id=":B_3_0" index="0" speed="20.12" length="13.16" shape="668.51,367.22 672.24,366.84 674.68,365.75 677.10,364.50 680.81,363.62"/>
        <lane id=":B_3_1" index="1" speed="20.12" length="13.16" shape="668.40,370.42 672.26,370.04 674.79,368.96 677.31,367.69 681.15,366.80"/>
        <lane id=":B_3_2" index="2" speed="20.12" length="13.16" shape="668.40,370.42 672.30,370.54 674.96,370.54 677.62,370.37 681.50,369.98"/>
    </edge>
    <edge id=":B_6" function="internal">
        <lane id=":B_6_0" index="0" speed="8.68" length="3.63" shape="668.40,370.42 671.94,371.23"/>
    </edge>
    <edge id=":B_10" function="internal">
        <lane id=":B_10_0" index="0" speed="8.68" length="12.97" shape="671.94,371.23 672.13,371.28 674.78,373.59 676.33,377.33 676.80,382.52"/>
    </edge>
    <edge id=":B_7" function="internal">
        <lane id=":B_7_0" index="0" speed="6.51" length="8.89" shape="673.60,382.48 673.29,380.07 672.28,378.32 670.58,377.24 668.19,376.81"/>
    </edge>
    <edge id=":B_8" function="internal">
        <lane id=":B_8_0" index="0" speed="9.58" length="18.91" shape="673.60,382.48 674.14,375.92 675.58,371.11 677.92,368.07 681.15,366.80"/>
        <lane id=":B_8_1" index="1" speed="8.93" length="16.31" shape="673.60,382.48 674.15,377.32 675.65,373.52 678.10,371.07 681.50,369.98"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="7.19" length="11.83" shape="1003.85,351.00 1003.33,347.08 1002.15,344.36 1000.30,342.86 997.80,342.56"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="17.88" length="27.11" shape="1003.85,351.00 1003.63,343.93 1003.60,337.36 1003.80,330.79 1004.26,323.72"/>
        <lane id=":C_1_1" index="1" speed="17.88" length="27.11" shape="1007.05,350.87 1006.82,343.85 1006.79,337.42 1006.99,330.98 1007.45,323.98"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="10.11" length="7.55" shape="1007.05,350.87 1007.73,343.95 1008.02,343.43"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" speed="10.11" length="17.24" shape="1008.02,343.43 1010.44,339.10 1015.17,336.33 1021.94,335.63"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="6.96" length="11.16" shape="1021.52,345.23 1017.90,345.43 1015.34,346.39 1013.86,348.11 1013.44,350.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="20.12" length="24.20" shape="1021.52,345.23 1014.18,344.44 1008.91,343.30 1004.02,342.45 997.80,342.56"/>
        <lane id=":C_5_1" index="1" speed="20.12" length="24.20" shape="1021.66,342.03 1014.14,341.24 1008.72,340.10 1003.72,339.26 997.45,339.37"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="10.07" length="7.63" shape="1021.80,338.83 1015.10,337.65 1014.40,337.22"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" speed="10.07" length="16.11" shape="1014.40,337.22 1010.47,334.78 1007.92,330.22 1007.45,323.98"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="6.89" length="10.53" shape="1017.02,324.73 1017.11,328.01 1017.99,330.39 1019.64,331.86 1022.08,332.44"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="17.88" length="26.36" shape="1017.02,324.73 1015.96,332.86 1014.69,338.80 1013.68,344.17 1013.44,350.60"/>
        <lane id=":C_9_1" index="1" speed="17.88" length="26.36" shape="1013.83,324.48 1012.77,332.75 1011.49,338.81 1010.48,344.28 1010.25,350.74"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="10.60" length="5.31" shape="1010.64,324.23 1009.59,329.43"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" speed="10.60" length="16.75" shape="1009.59,329.43 1009.40,330.37 1006.79,334.94 1002.81,337.94 997.45,339.37"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="7.58" length="10.85" shape="996.43,329.83 999.70,329.15 1002.09,327.91 1003.61,326.10 1004.26,323.72"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" speed="20.12" length="25.65" shape="996.43,329.83 1004.44,329.60 1010.31,330.45 1015.66,331.65 1022.08,332.44"/>
        <lane id=":C_13_1" index="1" speed="20.12" length="25.65" shape="996.77,333.01 1004.61,332.79 1010.33,333.65 1015.56,334.85 1021.94,335.63"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" speed="9.74" length="5.66" shape="997.11,336.19 1002.61,336.60 1002.73,336.68"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" speed="9.74" length="16.92" shape="1002.73,336.68 1006.63,339.16 1009.17,343.87 1010.25,350.74"/>
    </edge>
    <edge id=":D_0" function="internal">
        <lane id=":D_0_0" index="0" speed="20.12" length="13.82" shape="1401.15,359.16 1397.17,359.10 1394.46,359.93 1391.73,360.88 1387.72,361.22"/>
        <lane id=":D_0_1" index="1" speed="20.12" length="13.82" shape="1401.61,355.99 1397.54,355.92 1394.76,356.74 1391.97,357.69 1387.86,358.02"/>
        <lane id=":D_0_2" index="2" speed="20.12" length="13.82" shape="1401.61,355.99 1397.59,355.43 1394.83,355.15 1392.05,354.99 1388.00,354.82"/>
    </edge>
    <edge id=":D_3" function="internal">
        <lane id=":D_3_0" index="0" speed="9.50" length="3.11" shape="1401.61,355.99 1398.72,354.86"/>
    </edge>
    <edge id=":D_10" function="internal">
        <lane id=":D_10_0" index="0" speed="9.50" length="13.47" shape="1398.72,354.86 1398.54,354.79 1396.16,352.20 1394.49,348.23 1393.53,342.86"/>
    </edge>
    <edge id=":D_4" function="internal">
        <lane id=":D_4_0" index="0" speed="7.49" length="10.00" shape="1396.72,342.54 1397.32,345.37 1398.49,347.50 1400.24,348.93 1402.55,349.66"/>
    </edge>
    <edge id=":D_5" function="internal">
        <lane id=":D_5_0" index="0" speed="9.10" length="20.71" shape="1396.72,342.54 1396.76,349.49 1395.30,354.38 1392.33,357.22 1387.86,358.02"/>
        <lane id=":D_5_1" index="1" speed="8.45" length="17.69" shape="1396.72,342.54 1396.65,348.08 1395.18,351.97 1392.29,354.22 1388.00,354.82"/>
    </edge>
    <edge id=":D_7" function="internal">
        <lane id=":D_7_0" index="0" speed="6.22" length="9.05" shape="1388.27,348.43 1390.79,348.18 1392.51,347.16 1393.42,345.39 1393.53,342.86"/>
    </edge>
    <edge id=":D_8" function="internal">
        <lane id=":D_8_0" index="0" speed="20.12" length="14.17" shape="1388.27,348.43 1392.53,348.61 1395.44,348.77 1398.33,349.07 1402.55,349.66"/>
        <lane id=":D_8_1" index="1" speed="20.12" length="14.17" shape="1388.14,351.63 1392.29,351.80 1395.13,351.96 1397.96,352.25 1402.08,352.83"/>
    </edge>
    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="6.65" length="9.42" shape="1664.28,400.28 1661.61,400.52 1659.66,401.49 1658.44,403.19 1657.95,405.62"/>
    </edge>
    <edge id=":E_1" function="internal">
        <lane id=":E_1_0" index="0" speed="20.12" length="16.01" shape="1664.28,400.28 1659.61,399.58 1656.56,398.28 1653.53,396.81 1648.90,395.64"/>
        <lane id=":E_1_1" index="1" speed="20.12" length="16.01" shape="1664.41,397.09 1659.84,396.39 1656.86,395.09 1653.90,393.63 1649.37,392.47"/>
    </edge>
    <edge id=":E_3" function="internal">
        <lane id=":E_3_0" index="0" speed="8.57" length="3.86" shape="1664.54,393.89 1660.77,393.01"/>
    </edge>
    <edge id=":E_14" function="internal">
        <lane id=":E_14_0" index="0" speed="8.57" length="13.34" shape="1660.77,393.01 1660.55,392.96 1657.88,390.54 1656.53,386.65 1656.50,381.26"/>
    </edge>
    <edge id=":E_4" function="internal">
        <lane id=":E_4_0" index="0" speed="6.38" length="9.04" shape="1659.68,381.59 1659.78,384.09 1660.67,385.90 1662.34,387.04 1664.80,387.49"/>
    </edge>
    <edge id=":E_5" function="internal">
        <lane id=":E_5_0" index="0" speed="15.65" length="24.09" shape="1659.68,381.59 1657.95,405.62"/>
    </edge>
    <edge id=":E_6" function="internal">
        <lane id=":E_6_0" index="0" speed="8.61" length="5.20" shape="1659.68,381.59 1658.60,386.68"/>
    </edge>
    <edge id=":E_15" function="internal">
        <lane id=":E_15_0" index="0" speed="8.61" length="11.95" shape="1658.60,386.68 1658.57,386.85 1656.48,390.42 1653.41,392.29 1649.37,392.47"/>
    </edge>
    <edge id=":E_7" function="internal">
        <lane id=":E_7_0" index="0" speed="6.43" length="9.08" shape="1650.30,386.14 1652.79,386.15 1654.66,385.33 1655.89,383.71 1656.50,381.26"/>
    </edge>
    <edge id=":E_8" function="internal">
        <lane id=":E_8_0" index="0" speed="20.12" length="14.74" shape="1650.30,386.14 1654.58,386.76 1657.52,387.10 1660.48,387.31 1664.80,387.49"/>
        <lane id=":E_8_1" index="1" speed="20.12" length="14.74" shape="1649.84,389.31 1654.22,389.94 1657.22,390.29 1660.25,390.50 1664.67,390.69"/>
    </edge>
    <edge id=":E_10" function="internal">
        <lane id=":E_10_0" index="0" speed="9.77" length="4.22" shape="1649.84,389.31 1653.66,390.81 1653.73,390.90"/>
    </edge>
    <edge id=":E_16" function="internal">
        <lane id=":E_16_0" index="0" speed="9.77" length="15.83" shape="1653.73,390.90 1656.29,394.03 1657.71,398.97 1657.95,405.62"/>
    </edge>
    <edge id=":E_11" function="internal">
        <lane id=":E_11_0" index="0" speed="7.87" length="12.69" shape="1654.75,405.46 1654.55,401.51 1653.51,398.56 1651.62,396.60 1648.90,395.64"/>
    </edge>
    <edge id=":E_12" function="internal">
        <lane id=":E_12_0" index="0" speed="15.65" length="24.26" shape="1654.75,405.46 1656.50,381.26"/>
    </edge>
    <edge id=":E_13" function="internal">
        <lane id=":E_13_0" index="0" speed="9.41" length="7.45" shape="1654.75,405.46 1655.65,398.86 1655.95,398.13"/>
    </edge>
    <edge id=":E_17" function="internal">
        <lane id=":E_17_0" index="0" speed="9.41" length="12.46" shape="1655.95,398.13 1657.60,394.20 1660.61,391.47 1664.67,390.69"/>
    </edge>
    <edge id=":F_0" function="internal">
        <lane id=":F_0_0" index="0" speed="15.65" length="14.27" shape="677.55,795.64 663.35,796.97"/>
    </edge>
    <edge id=":F_1" function="internal">
        <lane id=":F_1_0" index="0" speed="7.85" length="4.04" shape="677.55,795.64 673.52,795.37"/>
    </edge>
    <edge id=":F_6" function="internal">
        <lane id=":F_6_0" index="0" speed="7.85" length="10.51" shape="673.52,795.37 670.66,793.86 668.97,791.10 668.45,787.10"/>
    </edge>
    <edge id=":F_2" function="internal">
        <lane id=":F_2_0" index="0" speed="6.32" length="9.04" shape="671.65,787.14 671.97,789.63 673.02,791.34 674.80,792.28 677.31,792.45"/>
    </edge>
    <edge id=":F_3" function="internal">
        <lane id=":F_3_0" index="0" speed="8.41" length="14.30" shape="671.65,787.14 671.08,791.10 669.51,794.05 666.94,796.01 663.35,796.97"/>
    </edge>
    <edge id=":F_4" function="internal">
        <lane id=":F_4_0" index="0" speed="7.00" length="9.59" shape="662.99,793.79 665.35,793.15 667.04,791.82 668.08,789.80 668.45,787.10"/>
    </edge>
    <edge id=":F_5" function="internal">
        <lane id=":F_5_0" index="0" speed="15.65" length="14.38" shape="662.99,793.79 677.31,792.45"/>
    </edge>
    <edge id=":G_0" function="internal">
        <lane id=":G_0_0" index="0" speed="6.73" length="9.79" shape="1036.44,769.59 1033.96,769.80 1032.12,770.88 1030.92,772.84 1030.37,775.67"/>
    </edge>
    <edge id=":G_1" function="internal">
        <lane id=":G_1_0" index="0" speed="15.65" length="21.07" shape="1036.44,769.59 1031.74,769.37 1025.91,769.29 1020.07,769.37 1015.37,769.59"/>
    </edge>
    <edge id=":G_2" function="internal">
        <lane id=":G_2_0" index="0" speed="9.11" length="5.27" shape="1036.44,769.59 1031.25,768.65"/>
    </edge>
    <edge id=":G_14" function="internal">
        <lane id=":G_14_0" index="0" speed="9.11" length="11.67" shape="1031.25,768.65 1027.49,766.77 1025.17,763.97 1024.28,760.24"/>
    </edge>
    <edge id=":G_3" function="internal">
        <lane id=":G_3_0" index="0" speed="7.06" length="9.80" shape="1030.67,759.98 1031.14,762.61 1032.30,764.56 1034.16,765.83 1036.70,766.40"/>
    </edge>
    <edge id=":G_4" function="internal">
        <lane id=":G_4_0" index="0" speed="17.88" length="15.53" shape="1030.67,759.98 1030.84,764.63 1030.86,767.83 1030.70,771.02 1030.37,775.67"/>
        <lane id=":G_4_1" index="1" speed="17.88" length="15.53" shape="1027.48,760.11 1027.64,764.66 1027.65,767.78 1027.50,770.90 1027.18,775.44"/>
    </edge>
    <edge id=":G_6" function="internal">
        <lane id=":G_6_0" index="0" speed="8.88" length="3.61" shape="1027.48,760.11 1026.89,763.67"/>
    </edge>
    <edge id=":G_15" function="internal">
        <lane id=":G_15_0" index="0" speed="8.88" length="13.62" shape="1026.89,763.67 1026.85,763.90 1024.63,766.74 1020.80,768.63 1015.37,769.59"/>
    </edge>
    <edge id=":G_7" function="internal">
        <lane id=":G_7_0" index="0" speed="6.76" length="9.57" shape="1015.13,766.40 1017.82,765.84 1019.71,764.65 1020.80,762.83 1021.08,760.38"/>
    </edge>
    <edge id=":G_8" function="internal">
        <lane id=":G_8_0" index="0" speed="15.65" length="21.58" shape="1015.13,766.40 1019.90,766.18 1025.91,766.10 1031.93,766.18 1036.70,766.40"/>
    </edge>
    <edge id=":G_9" function="internal">
        <lane id=":G_9_0" index="0" speed="8.44" length="6.10" shape="1015.13,766.40 1020.67,766.59 1021.18,766.80"/>
    </edge>
    <edge id=":G_16" function="internal">
        <lane id=":G_16_0" index="0" speed="8.44" length="11.63" shape="1021.18,766.80 1024.53,768.16 1026.70,771.11 1027.18,775.44"/>
    </edge>
    <edge id=":G_10" function="internal">
        <lane id=":G_10_0" index="0" speed="6.21" length="9.05" shape="1020.79,774.98 1020.61,772.45 1019.65,770.71 1017.90,769.76 1015.37,769.59"/>
    </edge>
    <edge id=":G_11" function="internal">
        <lane id=":G_11_0" index="0" speed="17.88" length="14.80" shape="1020.79,774.98 1021.10,770.65 1021.25,767.68 1021.24,764.71 1021.08,760.38"/>
        <lane id=":G_11_1" index="1" speed="17.88" length="14.80" shape="1023.99,775.21 1024.30,770.77 1024.45,767.73 1024.44,764.69 1024.28,760.24"/>
    </edge>
    <edge id=":G_13" function="internal">
        <lane id=":G_13_0" index="0" speed="8.82" length="4.11" shape="1023.99,775.21 1024.99,771.22"/>
    </edge>
    <edge id=":G_17" function="internal">
        <lane id=":G_17_0" index="0" speed="8.82" length="13.51" shape="1024.99,771.22 1025.04,770.99 1027.52,768.12 1031.40,766.59 1036.70,766.40"/>
    </edge>
    <edge id=":H_0" function="internal">
        <lane id=":H_0_0" index="0" speed="6.93" length="9.42" shape="1634.93,823.89 1634.47,821.49 1633.30,819.71 1631.43,818.55 1628.85,818.00"/>
    </edge>
    <edge id=":H_1" function="internal">
        <lane id=":H_1_0" index="0" speed="15.65" length="14.27" shape="1634.93,823.89 1634.83,820.26 1634.81,816.76 1634.87,813.26 1635.02,809.62"/>
    </edge>
    <edge id=":H_2" function="internal">
        <lane id=":H_2_0" index="0" speed="15.65" length="13.99" shape="1638.21,809.78 1638.07,813.37 1638.01,816.77 1638.03,820.17 1638.13,823.76"/>
    </edge>
    <edge id=":H_3" function="internal">
        <lane id=":H_3_0" index="0" speed="7.94" length="3.94" shape="1638.21,809.78 1637.47,813.65"/>
    </edge>
    <edge id=":H_6" function="internal">
        <lane id=":H_6_0" index="0" speed="7.94" length="10.38" shape="1637.47,813.65 1635.65,816.31 1632.78,817.76 1628.85,818.00"/>
    </edge>
    <edge id=":H_4" function="internal">
        <lane id=":H_4_0" index="0" speed="6.44" length="9.03" shape="1629.11,814.81 1631.59,814.66 1633.40,813.74 1634.55,812.07 1635.02,809.62"/>
    </edge>
    <edge id=":H_5" function="internal">
        <lane id=":H_5_0" index="0" speed="8.36" length="14.14" shape="1629.11,814.81 1632.93,815.64 1635.71,817.40 1637.44,820.11 1638.13,823.76"/>
    </edge>

    <edge id="A_B" from="A" to="B" priority="3" type="arterial">
        <lane id="A_B_0" index="0" speed="20.12" length="283.50" shape="385.17,357.66 668.51,367.22"/>
        <lane id="A_B_1" index="1" speed="20.12" length="283.50" shape="385.07,360.86 668.40,370.42"/>
    </edge>
    <edge id="A_nA" from="A" to="nA" priority="1" type="local">
        <lane id="A_nA_0" index="0" speed="15.65" length="294.24" shape="378.89,373.11 358.62,666.65"/>
    </edge>
    <edge id="A_sA" from="A" to="sA" priority="1" type="local">
        <lane id="A_sA_0" index="0" speed="15.65" length="317.38" shape="376.40,348.75 375.41,31.37"/>
    </edge>
    <edge id="A_wA" from="A" to="wA" priority="3" type="arterial">
        <lane id="A_wA_0" index="0" speed="20.12" length="370.46" shape="370.31,367.37 0.21,383.76"/>
        <lane id="A_wA_1" index="1" speed="20.12" length="370.46" shape="370.17,364.17 0.07,380.56"/>
    </edge>
    <edge id="B_A" from="B" to="A" priority="3" type="arterial">
        <lane id="B_A_0" index="0" speed="20.12" length="283.50" shape="668.19,376.81 384.85,367.25"/>
        <lane id="B_A_1" index="1" speed="20.12" length="283.50" shape="668.30,373.61 384.96,364.05"/>
    </edge>
    <edge id="B_C" from="B" to="C" priority="3" type="arterial">
        <lane id="B_C_0" index="0" speed="20.12" length="317.42" shape="680.81,363.62 996.43,329.83"/>
        <lane id="B_C_1" index="1" speed="20.12" length="317.42" shape="681.15,366.80 996.77,333.01"/>
        <lane id="B_C_2" index="2" speed="20.12" length="317.42" shape="681.50,369.98 997.11,336.19"/>
    </edge>
    <edge id="B_F" from="B" to="F" priority="1" type="local">
        <lane id="B_F_0" index="0" speed="15.65" length="404.65" shape="676.80,382.52 671.65,787.14"/>
    </edge>
    <edge id="C_B" from="C" to="B" priority="3" type="arterial">
        <lane id="C_B_0" index="0" speed="20.12" length="317.42" shape="997.80,342.56 682.18,376.34"/>
        <lane id="C_B_1" index="1" speed="20.12" length="317.42" shape="997.45,339.37 681.84,373.16"/>
    </edge>
    <edge id="C_D" from="C" to="D" priority="3" type="arterial">
        <lane id="C_D_0" index="0" speed="20.12" length="366.55" shape="1022.08,332.44 1388.27,348.43"/>
        <lane id="C_D_1" index="1" speed="20.12" length="366.55" shape="1021.94,335.63 1388.14,351.63"/>
    </edge>
    <edge id="C_G" from="C" to="G" priority="2" type="collector">
        <lane id="C_G_0" index="0" speed="17.88" length="409.74" shape="1013.44,350.60 1030.67,759.98"/>
        <lane id="C_G_1" index="1" speed="17.88" length="409.74" shape="1010.25,350.74 1027.48,760.11"/>
    </edge>
    <edge id="C_sC" from="C" to="sC" priority="2" type="collector">
        <lane id="C_sC_0" index="0" speed="17.88" length="325.12" shape="1004.26,323.72 1029.89,-0.38"/>
        <lane id="C_sC_1" index="1" speed="17.88" length="325.12" shape="1007.45,323.98 1033.08,-0.13"/>
    </edge>
    <edge id="D_C" from="D" to="C" priority="3" type="arterial">
        <lane id="D_C_0" index="0" speed="20.12" length="366.55" shape="1387.72,361.22 1021.52,345.23"/>
        <lane id="D_C_1" index="1" speed="20.12" length="366.55" shape="1387.86,358.02 1021.66,342.03"/>
        <lane id="D_C_2" index="2" speed="20.12" length="366.55" shape="1388.00,354.82 1021.80,338.83"/>
    </edge>
    <edge id="D_E" from="D" to="E" priority="3" type="arterial">
        <lane id="D_E_0" index="0" speed="20.12" length="250.43" shape="1402.55,349.66 1650.30,386.14"/>
        <lane id="D_E_1" index="1" speed="20.12" length="250.43" shape="1402.08,352.83 1649.84,389.31"/>
    </edge>
    <edge id="D_sD" from="D" to="sD" priority="1" type="local">
        <lane id="D_sD_0" index="0" speed="15.65" length="281.62" shape="1393.53,342.86 1365.28,62.66"/>
    </edge>
    <edge id="E_D" from="E" to="D" priority="3" type="arterial">
        <lane id="E_D_0" index="0" speed="20.12" length="250.43" shape="1648.90,395.64 1401.15,359.16"/>
        <lane id="E_D_1" index="1" speed="20.12" length="250.43" shape="1649.37,392.47 1401.61,355.99"/>
    </edge>
    <edge id="E_H" from="E" to="H" priority="1" type="local">
        <lane id="E_H_0" index="0" speed="15.65" length="404.65" shape="1657.95,405.62 1638.21,809.78"/>
    </edge>
    <edge id="E_eE" from="E" to="eE" priority="3" type="arterial">
        <lane id="E_eE_0" index="0" speed="20.12" length="381.45" shape="1664.80,387.49 2045.94,403.01"/>
        <lane id="E_eE_1" index="1" speed="20.12" length="381.45" shape="1664.67,390.69 2045.81,406.21"/>
    </edge>
    <edge id="E_sE" from="E" to="sE" priority="1" type="local">
        <lane id="E_sE_0" index="0" speed="15.65" length="314.58" shape="1656.50,381.26 1688.51,68.32"/>
    </edge>
    <edge id="F_B" from="F" to="B" priority="1" type="local">
        <lane id="F_B_0" index="0" speed="15.65" length="404.65" shape="668.45,787.10 673.60,382.48"/>
    </edge>
    <edge id="F_G" from="F" to="G" priority="1" type="local">
        <lane id="F_G_0" index="0" speed="15.65" length="338.83" shape="677.31,792.45 1015.13,766.40"/>
    </edge>
    <edge id="F_wF" from="F" to="wF" priority="1" type="local">
        <lane id="F_wF_0" index="0" speed="15.65" length="358.39" shape="663.35,796.97 307.20,837.03"/>
    </edge>
    <edge id="G_C" from="G" to="C" priority="2" type="collector">
        <lane id="G_C_0" index="0" speed="17.88" length="409.74" shape="1021.08,760.38 1003.85,351.00"/>
        <lane id="G_C_1" index="1" speed="17.88" length="409.74" shape="1024.28,760.24 1007.05,350.87"/>
    </edge>
    <edge id="G_F" from="G" to="F" priority="1" type="local">
        <lane id="G_F_0" index="0" speed="15.65" length="338.83" shape="1015.37,769.59 677.55,795.64"/>
    </edge>
    <edge id="G_H" from="G" to="H" priority="1" type="local">
        <lane id="G_H_0" index="0" speed="15.65" length="594.39" shape="1036.70,766.40 1629.11,814.81"/>
    </edge>
    <edge id="G_nG" from="G" to="nG" priority="2" type="collector">
        <lane id="G_nG_0" index="0" speed="17.88" length="349.21" shape="1030.37,775.67 1005.31,1123.97"/>
        <lane id="G_nG_1" index="1" speed="17.88" length="349.21" shape="1027.18,775.44 1002.12,1123.74"/>
    </edge>
    <edge id="H_E" from="H" to="E" priority="1" type="local">
        <lane id="H_E_0" index="0" speed="15.65" length="404.65" shape="1635.02,809.62 1654.75,405.46"/>
    </edge>
    <edge id="H_G" from="H" to="G" priority="1" type="local">
        <lane id="H_G_0" index="0" speed="15.65" length="594.39" shape="1628.85,818.00 1036.44,769.59"/>
    </edge>
    <edge id="H_nH" from="H" to="nH" priority="1" type="local">
        <lane id="H_nH_0" index="0" speed="15.65" length="316.32" shape="1638.13,823.76 1650.77,1139.84"/>
    </edge>
    <edge id="eE_E" from="eE" to="E" priority="3" type="arterial">
        <lane id="eE_E_0" index="0" speed="20.12" length="381.45" shape="2045.41,415.80 1664.28,400.28"/>
        <lane id="eE_E_1" index="1" speed="20.12" length="381.45" shape="2045.54,412.61 1664.41,397.09"/>
        <lane id="eE_E_2" index="2" speed="20.12" length="381.45" shape="2045.67,409.41 1664.54,393.89"/>
    </edge>
    <edge id="nA_A" from="nA" to="A" priority="1" type="local">
        <lane id="nA_A_0" index="0" speed="15.65" length="294.24" shape="355.42,666.43 375.70,372.89"/>
    </edge>
    <edge id="nG_G" from="nG" to="G" priority="2" type="collector">
        <lane id="nG_G_0" index="0" speed="17.88" length="349.21" shape="995.73,1123.29 1020.79,774.98"/>
        <lane id="nG_G_1" index="1" speed="17.88" length="349.21" shape="998.92,1123.52 1023.99,775.21"/>
    </edge>
    <edge id="nH_H" from="nH" to="H" priority="1" type="local">
        <lane id="nH_H_0" index="0" speed="15.65" length="316.32" shape="1647.57,1139.96 1634.93,823.89"/>
    </edge>
    <edge id="sA_A" from="sA" to="A" priority="1" type="local">
        <lane id="sA_A_0" index="0" speed="15.65" length="317.38" shape="378.61,31.37 379.60,348.74"/>
    </edge>
    <edge id="sC_C" from="sC" to="C" priority="2" type="collector">
        <lane id="sC_C_0" index="0" speed="17.88" length="325.12" shape="1042.66,0.63 1017.02,324.73"/>
        <lane id="sC_C_1" index="1" speed="17.88" length="325.12" shape="1039.47,0.38 1013.83,324.48"/>
        <lane id="sC_C_2" index="2" speed="17.88" length="325.12" shape="1036.28,0.13 1010.64,324.23"/>
    </edge>
    <edge id="sD_D" from="sD" to="D" priority="1" type="local">
        <lane id="sD_D_0" index="0" speed="15.65" length="281.62" shape="1368.46,62.34 1396.72,342.54"/>
    </edge>
    <edge id="sE_E" from="sE" to="E" priority="1" type="local">
        <lane id="sE_E_0" index="0" speed="15.65" length="314.58" shape="1691.69,68.64 1659.68,381.59"/>
    </edge>
    <edge id="wA_A" from="wA" to="A" priority="3" type="arterial">
        <lane id="wA_A_0" index="0" speed="20.12" length="370.46" shape="-0.35,370.97 369.75,354.58"/>
        <lane id="wA_A_1" index="1" speed="20.12" length="370.46" shape="-0.21,374.16 369.89,357.78"/>
        <lane id="wA_A_2" index="2" speed="20.12" length="370.46" shape="-0.07,377.36 370.03,360.97"/>
    </edge>
    <edge id="wF_F" from="wF" to="F" priority="1" type="local">
        <lane id="wF_F_0" index="0" speed="15.65" length="358.39" shape="306.84,833.85 662.99,793.79"/>
    </edge>

    <tlLogic id="A" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGrrrrGGGrrrr"/>
        <phase duration="4"  state="yyyrrrryyyrrrr"/>
        <phase duration="10" state="rrrGrrrrrrGrrr"/>
        <phase duration="4"  state="rrryrrrrrryrrr"/>
        <phase duration="31" state="rrrrGGgrrrrGGg"/>
        <phase duration="4"  state="rrrryyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="B" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGGGGgrrr"/>
        <phase duration="4"  state="Gyyyyyyrrr"/>
        <phase duration="31" state="GrrrrrrGGG"/>
        <phase duration="4"  state="Grrrrrryyy"/>
    </tlLogic>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrrGGGrrrrrGGGr"/>
        <phase duration="4"  state="rrrryyyrrrrryyyr"/>
        <phase duration="10" state="rrrrrrrGrrrrrrrG"/>
        <phase duration="4"  state="rrrrrrryrrrrrrry"/>
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="4"  state="yyygrrrryyygrrrr"/>
        <phase duration="10" state="rrrGrrrrrrrGrrrr"/>
        <phase duration="4"  state="rrryrrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="D" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrGGG"/>
        <phase duration="4"  state="yyyyrrrGyy"/>
        <phase duration="31" state="rrrrGGGGrr"/>
        <phase duration="4"  state="rrrryyyGrr"/>
    </tlLogic>
    <tlLogic id="E" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGrrrrGGGrrrr"/>
        <phase duration="4"  state="yyyrrrryyyrrrr"/>
        <phase duration="10" state="rrrGrrrrrrGrrr"/>
        <phase duration="4"  state="rrryrrrrrryrrr"/>
        <phase duration="31" state="rrrrGGgrrrrGGg"/>
        <phase duration="4"  state="rrrryyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="F" type="static" programID="0" offset="0">
        <phase duration="31" state="GgrrGG"/>
        <phase duration="4"  state="yyrrGy"/>
        <phase duration="31" state="rrGGGr"/>
        <phase duration="4"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="G" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrGGGgrrrGGGg"/>
        <phase duration="4"  state="rrryyyyrrryyyy"/>
        <phase duration="31" state="GGgrrrrGGgrrrr"/>
        <phase duration="4"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="H" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrr"/>
        <phase duration="4"  state="Gyyyrr"/>
        <phase duration="31" state="GrrrGG"/>
        <phase duration="4"  state="Grrryy"/>
    </tlLogic>

    <junction id="A" type="traffic_light" x="378.04" y="362.22" incLanes="B_A_0 B_A_1 sA_A_0 wA_A_0 wA_A_1 wA_A_2 nA_A_0" intLanes=":A_0_0 :A_1_0 :A_1_1 :A_14_0 :A_4_0 :A_5_0 :A_15_0 :A_7_0 :A_8_0 :A_8_1 :A_16_0 :A_11_0 :A_12_0 :A_17_0" shape="384.80,368.85 385.23,356.06 383.00,355.18 382.22,354.16 381.66,352.74 381.32,350.93 381.20,348.73 374.80,348.75 374.23,351.00 373.52,351.81 372.53,352.41 371.24,352.80 369.67,352.98 370.38,368.97 372.57,369.31 373.31,369.83 373.81,370.58 374.08,371.56 374.10,372.78 380.49,373.22 381.10,370.73 381.72,369.88 382.54,369.28 383.57,368.94">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="B" type="traffic_light" x="675.33" y="372.25" incLanes="C_B_0 C_B_1 A_B_0 A_B_1 F_B_0" intLanes=":B_0_0 :B_1_0 :B_1_1 :B_3_0 :B_3_1 :B_3_2 :B_10_0 :B_7_0 :B_8_0 :B_8_1" shape="682.35,377.94 680.64,362.03 678.01,362.54 676.13,363.30 674.62,364.15 673.10,364.93 671.21,365.47 668.57,365.62 668.13,378.41 670.30,378.92 671.06,379.49 671.59,380.27 671.91,381.26 672.00,382.46 678.40,382.54 678.86,380.17 679.41,379.30 680.18,378.63 681.16,378.18">
        <request index="0" response="0000000000" foes="0001000000" cont="0"/>
        <request index="1" response="0000000000" foes="1111000000" cont="0"/>
        <request index="2" response="0000000000" foes="1111000000" cont="0"/>
        <request index="3" response="0000000000" foes="1100000000" cont="0"/>
        <request index="4" response="0000000000" foes="1100000000" cont="0"/>
        <request index="5" response="0000000000" foes="1100000000" cont="0"/>
        <request index="6" response="0000000111" foes="1100000111" cont="1"/>
        <request index="7" response="0000000110" foes="0000000110" cont="0"/>
        <request index="8" response="0001111110" foes="0001111110" cont="0"/>
        <request index="9" response="0001111110" foes="0001111110" cont="0"/>
    </junction>
    <junction id="C" type="traffic_light" x="1008.05" y="336.63" incLanes="G_C_0 G_C_1 D_C_0 D_C_1 D_C_2 sC_C_0 sC_C_1 sC_C_2 B_C_0 B_C_1 B_C_2" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_16_0 :C_4_0 :C_5_0 :C_5_1 :C_17_0 :C_8_0 :C_9_0 :C_9_1 :C_18_0 :C_12_0 :C_13_0 :C_13_1 :C_19_0" shape="1002.25,351.07 1015.04,350.53 1015.68,348.35 1016.56,347.61 1017.81,347.11 1019.44,346.85 1021.45,346.82 1022.15,330.84 1019.98,330.10 1019.27,329.26 1018.80,328.10 1018.58,326.64 1018.61,324.86 1002.66,323.60 1001.81,325.89 1000.90,326.75 999.68,327.43 998.13,327.93 996.26,328.24 997.97,344.15 1000.21,344.73 1001.03,345.66 1001.64,347.03 1002.05,348.84">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D" type="traffic_light" x="1396.22" y="353.58" incLanes="E_D_0 E_D_1 sD_D_0 C_D_0 C_D_1" intLanes=":D_0_0 :D_0_1 :D_0_2 :D_10_0 :D_4_0 :D_5_0 :D_5_1 :D_7_0 :D_8_0 :D_8_1" shape="1400.92,360.74 1402.78,348.08 1400.52,347.19 1399.68,346.36 1399.03,345.29 1398.57,343.96 1398.31,342.38 1391.94,343.02 1391.72,345.22 1391.24,345.97 1390.52,346.48 1389.55,346.77 1388.34,346.83 1387.65,362.81 1390.50,362.69 1392.59,362.19 1394.31,361.52 1396.01,360.91 1398.09,360.57">
        <request index="0" response="0000000000" foes="0001100000" cont="0"/>
        <request index="1" response="0000000000" foes="0001100000" cont="0"/>
        <request index="2" response="0000000000" foes="0001100000" cont="0"/>
        <request index="3" response="1110000000" foes="1111100000" cont="1"/>
        <request index="4" response="1100000000" foes="1100000000" cont="0"/>
        <request index="5" response="1100001111" foes="1100001111" cont="0"/>
        <request index="6" response="1100001111" foes="1100001111" cont="0"/>
        <request index="7" response="0000000000" foes="0000001000" cont="0"/>
        <request index="8" response="0000000000" foes="0001111000" cont="0"/>
        <request index="9" response="0000000000" foes="0001111000" cont="0"/>
    </junction>
    <junction id="E" type="traffic_light" x="1657.01" y="391.98" incLanes="eE_E_0 eE_E_1 eE_E_2 sE_E_0 D_E_0 D_E_1 H_E_0" intLanes=":E_0_0 :E_1_0 :E_1_1 :E_14_0 :E_4_0 :E_5_0 :E_15_0 :E_7_0 :E_8_0 :E_8_1 :E_16_0 :E_11_0 :E_12_0 :E_17_0" shape="1664.21,401.88 1664.86,385.89 1662.69,385.36 1661.97,384.78 1661.49,383.98 1661.26,382.97 1661.27,381.75 1654.91,381.10 1654.24,383.28 1653.61,383.98 1652.78,384.43 1651.76,384.62 1650.54,384.56 1648.67,397.22 1651.32,398.44 1652.21,399.62 1652.82,401.17 1653.13,403.09 1653.15,405.38 1659.54,405.69 1660.15,403.49 1660.81,402.74 1661.71,402.22 1662.84,401.94">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="F" type="traffic_light" x="669.95" y="794.62" incLanes="G_F_0 B_F_0 wF_F_0" intLanes=":F_0_0 :F_6_0 :F_2_0 :F_3_0 :F_4_0 :F_5_0" shape="677.67,797.23 677.18,790.85 674.97,790.58 674.20,790.08 673.66,789.35 673.34,788.37 673.25,787.16 666.85,787.08 666.37,789.73 665.81,790.70 665.03,791.43 664.03,791.94 662.81,792.20 663.53,798.56">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="G" type="traffic_light" x="1026.17" y="767.15" incLanes="H_G_0 C_G_0 C_G_1 F_G_0 nG_G_0 nG_G_1" intLanes=":G_0_0 :G_1_0 :G_14_0 :G_3_0 :G_4_0 :G_4_1 :G_15_0 :G_7_0 :G_8_0 :G_16_0 :G_10_0 :G_11_0 :G_11_1 :G_17_0" shape="1036.31,771.19 1036.83,764.81 1034.38,764.11 1033.51,763.41 1032.86,762.47 1032.45,761.31 1032.27,759.91 1019.48,760.45 1019.06,762.71 1018.45,763.53 1017.57,764.16 1016.42,764.58 1015.01,764.80 1015.50,771.18 1017.68,771.45 1018.42,771.95 1018.91,772.68 1019.18,773.65 1019.20,774.86 1031.97,775.78 1032.60,773.09 1033.23,772.17 1034.05,771.55 1035.08,771.23">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="H" type="traffic_light" x="1636.26" y="817.00" incLanes="nH_H_0 E_H_0 G_H_0" intLanes=":H_0_0 :H_1_0 :H_2_0 :H_6_0 :H_4_0 :H_5_0" shape="1633.34,823.96 1639.73,823.70 1639.62,820.75 1639.55,818.57 1639.54,816.78 1639.58,814.98 1639.67,812.80 1639.81,809.86 1633.42,809.55 1632.87,811.73 1632.28,812.46 1631.47,812.95 1630.46,813.20 1629.24,813.22 1628.72,819.59 1631.21,820.24 1632.10,820.87 1632.75,821.69 1633.16,822.72">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="eE" type="dead_end" x="2045.74" y="407.81" incLanes="E_eE_0 E_eE_1" intLanes="" shape="2045.74,407.81 2046.00,401.42 2045.74,407.81"/>
    <junction id="nA" type="dead_end" x="357.02" y="666.54" incLanes="A_nA_0" intLanes="" shape="357.02,666.54 360.21,666.76 357.02,666.54"/>
    <junction id="nG" type="dead_end" x="1000.52" y="1123.63" incLanes="G_nG_0 G_nG_1" intLanes="" shape="1000.52,1123.63 1006.90,1124.09 1000.52,1123.63"/>
    <junction id="nH" type="dead_end" x="1649.17" y="1139.90" incLanes="H_nH_0" intLanes="" shape="1649.17,1139.90 1652.37,1139.77 1649.17,1139.90"/>
    <junction id="sA" type="dead_end" x="377.01" y="31.37" incLanes="A_sA_0" intLanes="" shape="377.01,31.37 373.81,31.38 377.01,31.37"/>
    <junction id="sC" type="dead_end" x="1034.68" y="0.00" incLanes="C_sC_0 C_sC_1" intLanes="" shape="1034.68,0.00 1028.30,-0.50 1034.68,0.00"/>
    <junction id="sD" type="dead_end" x="1366.87" y="62.50" incLanes="D_sD_0" intLanes="" shape="1366.87,62.50 1363.69,62.82 1366.87,62.50"/>
    <junction id="sE" type="dead_end" x="1690.10" y="68.48" incLanes="E_sE_0" intLanes="" shape="1690.10,68.48 1686.92,68.15 1690.10,68.48"/>
    <junction id="wA" type="dead_end" x="0.00" y="378.96" incLanes="A_wA_0 A_wA_1" intLanes="" shape="0.00,378.96 0.28,385.35 0.00,378.96"/>
    <junction id="wF" type="dead_end" x="307.02" y="835.44" incLanes="F_wF_0" intLanes="" shape="307.02,835.44 307.38,838.62 307.02,835.44"/>

    <junction id=":A_14_0" type="internal" x="381.23" y="362.99" incLanes=":A_3_0 wA_A_0 wA_A_1" intLanes=":A_5_0 :A_6_0 :A_7_0 :A_8_0 :A_8_1 :A_12_0 :A_13_0"/>
    <junction id=":A_15_0" type="internal" x="378.71" y="356.18" incLanes=":A_6_0 nA_A_0" intLanes=":A_1_0 :A_1_1 :A_3_0 :A_8_0 :A_8_1 :A_10_0 :A_11_0 :A_12_0"/>
    <junction id=":A_16_0" type="internal" x="374.23" y="361.57" incLanes=":A_10_0 B_A_0 B_A_1" intLanes=":A_0_0 :A_1_0 :A_1_1 :A_5_0 :A_6_0 :A_12_0 :A_13_0"/>
    <junction id=":A_17_0" type="internal" x="376.55" y="367.82" incLanes=":A_13_0 sA_A_0" intLanes=":A_1_0 :A_1_1 :A_3_0 :A_4_0 :A_5_0 :A_8_0 :A_8_1 :A_10_0"/>
    <junction id=":B_10_0" type="internal" x="671.94" y="371.23" incLanes=":B_6_0 C_B_0 C_B_1" intLanes=":B_0_0 :B_1_0 :B_1_1 :B_8_0 :B_8_1"/>
    <junction id=":C_16_0" type="internal" x="1008.02" y="343.43" incLanes=":C_3_0 sC_C_0 sC_C_1" intLanes=":C_5_0 :C_5_1 :C_7_0 :C_8_0 :C_9_0 :C_9_1 :C_13_0 :C_13_1 :C_15_0"/>
    <junction id=":C_17_0" type="internal" x="1014.40" y="337.22" incLanes=":C_7_0 B_C_0 B_C_1" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_9_0 :C_9_1 :C_11_0 :C_12_0 :C_13_0 :C_13_1"/>
    <junction id=":C_18_0" type="internal" x="1009.59" y="329.43" incLanes=":C_11_0 G_C_0 G_C_1" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_5_0 :C_5_1 :C_7_0 :C_13_0 :C_13_1 :C_15_0"/>
    <junction id=":C_19_0" type="internal" x="1002.73" y="336.68" incLanes=":C_15_0 D_C_0 D_C_1" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_4_0 :C_5_0 :C_5_1 :C_9_0 :C_9_1 :C_11_0"/>
    <junction id=":D_10_0" type="internal" x="1398.72" y="354.86" incLanes=":D_3_0 C_D_0 C_D_1" intLanes=":D_5_0 :D_5_1 :D_7_0 :D_8_0 :D_8_1"/>
    <junction id=":E_14_0" type="internal" x="1660.77" y="393.01" incLanes=":E_3_0 D_E_0 D_E_1" intLanes=":E_5_0 :E_6_0 :E_7_0 :E_8_0 :E_8_1 :E_12_0 :E_13_0"/>
    <junction id=":E_15_0" type="internal" x="1658.60" y="386.68" incLanes=":E_6_0 H_E_0" intLanes=":E_1_0 :E_1_1 :E_3_0 :E_8_0 :E_8_1 :E_10_0 :E_11_0 :E_12_0"/>
    <junction id=":E_16_0" type="internal" x="1653.73" y="390.90" incLanes=":E_10_0 eE_E_0 eE_E_1" intLanes=":E_0_0 :E_1_0 :E_1_1 :E_5_0 :E_6_0 :E_12_0 :E_13_0"/>
    <junction id=":E_17_0" type="internal" x="1655.95" y="398.13" incLanes=":E_13_0 sE_E_0" intLanes=":E_1_0 :E_1_1 :E_3_0 :E_4_0 :E_5_0 :E_8_0 :E_8_1 :E_10_0"/>
    <junction id=":F_6_0" type="internal" x="673.52" y="795.37" incLanes=":F_1_0 wF_F_0" intLanes=":F_3_0 :F_4_0 :F_5_0"/>
    <junction id=":G_14_0" type="internal" x="1031.25" y="768.65" incLanes=":G_2_0 F_G_0" intLanes=":G_4_0 :G_4_1 :G_6_0 :G_7_0 :G_8_0 :G_11_0 :G_11_1 :G_13_0"/>
    <junction id=":G_15_0" type="internal" x="1026.89" y="763.67" incLanes=":G_6_0 nG_G_0 nG_G_1" intLanes=":G_1_0 :G_2_0 :G_8_0 :G_9_0 :G_10_0 :G_11_0 :G_11_1"/>
    <junction id=":G_16_0" type="internal" x="1021.18" y="766.80" incLanes=":G_9_0 H_G_0" intLanes=":G_0_0 :G_1_0 :G_4_0 :G_4_1 :G_6_0 :G_11_0 :G_11_1 :G_13_0"/>
    <junction id=":G_17_0" type="internal" x="1024.99" y="771.22" incLanes=":G_13_0 C_G_0 C_G_1" intLanes=":G_1_0 :G_2_0 :G_3_0 :G_4_0 :G_4_1 :G_8_0 :G_9_0"/>
    <junction id=":H_6_0" type="internal" x="1637.47" y="813.65" incLanes=":H_3_0 nH_H_0" intLanes=":H_0_0 :H_1_0 :H_5_0"/>

    <connection from="A_B" to="B_C" fromLane="0" toLane="0" via=":B_3_0" tl="B" linkIndex="3" dir="s" state="O"/>
    <connection from="A_B" to="B_C" fromLane="1" toLane="1" via=":B_3_1" tl="B" linkIndex="4" dir="s" state="O"/>
    <connection from="A_B" to="B_C" fromLane="1" toLane="2" via=":B_3_2" tl="B" linkIndex="5" dir="s" state="O"/>
    <connection from="A_B" to="B_F" fromLane="1" toLane="0" via=":B_6_0" tl="B" linkIndex="6" dir="l" state="o"/>
    <connection from="B_A" to="A_nA" fromLane="0" toLane="0" via=":A_0_0" tl="A" linkIndex="0" dir="r" state="O"/>
    <connection from="B_A" to="A_wA" fromLane="0" toLane="0" via=":A_1_0" tl="A" linkIndex="1" dir="s" state="O"/>
    <connection from="B_A" to="A_wA" fromLane="1" toLane="1" via=":A_1_1" tl="A" linkIndex="2" dir="s" state="O"/>
    <connection from="B_A" to="A_sA" fromLane="1" toLane="0" via=":A_3_0" tl="A" linkIndex="3" dir="l" state="o"/>
    <connection from="B_C" to="C_sC" fromLane="0" toLane="0" via=":C_12_0" tl="C" linkIndex="12" dir="r" state="O"/>
    <connection from="B_C" to="C_D" fromLane="0" toLane="0" via=":C_13_0" tl="C" linkIndex="13" dir="s" state="O"/>
    <connection from="B_C" to="C_D" fromLane="1" toLane="1" via=":C_13_1" tl="C" linkIndex="14" dir="s" state="O"/>
    <connection from="B_C" to="C_G" fromLane="2" toLane="1" via=":C_15_0" tl="C" linkIndex="15" dir="l" state="o"/>
    <connection from="B_F" to="F_G" fromLane="0" toLane="0" via=":F_2_0" tl="F" linkIndex="2" dir="r" state="o"/>
    <connection from="B_F" to="F_wF" fromLane="0" toLane="0" via=":F_3_0" tl="F" linkIndex="3" dir="l" state="o"/>
    <connection from="C_B" to="B_F" fromLane="0" toLane="0" via=":B_0_0" tl="B" linkIndex="0" dir="r" state="O"/>
    <connection from="C_B" to="B_A" fromLane="0" toLane="0" via=":B_1_0" tl="B" linkIndex="1" dir="s" state="O"/>
    <connection from="C_B" to="B_A" fromLane="1" toLane="1" via=":B_1_1" tl="B" linkIndex="2" dir="s" state="O"/>
    <connection from="C_D" to="D_sD" fromLane="0" toLane="0" via=":D_7_0" tl="D" linkIndex="7" dir="r" state="O"/>
    <connection from="C_D" to="D_E" fromLane="0" toLane="0" via=":D_8_0" tl="D" linkIndex="8" dir="s" state="O"/>
    <connection from="C_D" to="D_E" fromLane="1" toLane="1" via=":D_8_1" tl="D" linkIndex="9" dir="s" state="O"/>
    <connection from="C_G" to="G_H" fromLane="0" toLane="0" via=":G_3_0" tl="G" linkIndex="3" dir="r" state="O"/>
    <connection from="C_G" to="G_nG" fromLane="0" toLane="0" via=":G_4_0" tl="G" linkIndex="4" dir="s" state="O"/>
    <connection from="C_G" to="G_nG" fromLane="1" toLane="1" via=":G_4_1" tl="G" linkIndex="5" dir="s" state="O"/>
    <connection from="C_G" to="G_F" fromLane="1" toLane="0" via=":G_6_0" tl="G" linkIndex="6" dir="l" state="o"/>
    <connection from="D_C" to="C_G" fromLane="0" toLane="0" via=":C_4_0" tl="C" linkIndex="4" dir="r" state="O"/>
    <connection from="D_C" to="C_B" fromLane="0" toLane="0" via=":C_5_0" tl="C" linkIndex="5" dir="s" state="O"/>
    <connection from="D_C" to="C_B" fromLane="1" toLane="1" via=":C_5_1" tl="C" linkIndex="6" dir="s" state="O"/>
    <connection from="D_C" to="C_sC" fromLane="2" toLane="1" via=":C_7_0" tl="C" linkIndex="7" dir="l" state="o"/>
    <connection from="D_E" to="E_sE" fromLane="0" toLane="0" via=":E_7_0" tl="E" linkIndex="7" dir="r" state="O"/>
    <connection from="D_E" to="E_eE" fromLane="0" toLane="0" via=":E_8_0" tl="E" linkIndex="8" dir="s" state="O"/>
    <connection from="D_E" to="E_eE" fromLane="1" toLane="1" via=":E_8_1" tl="E" linkIndex="9" dir="s" state="O"/>
    <connection from="D_E" to="E_H" fromLane="1" toLane="0" via=":E_10_0" tl="E" linkIndex="10" dir="l" state="o"/>
    <connection from="E_D" to="D_C" fromLane="0" toLane="0" via=":D_0_0" tl="D" linkIndex="0" dir="s" state="O"/>
    <connection from="E_D" to="D_C" fromLane="1" toLane="1" via=":D_0_1" tl="D" linkIndex="1" dir="s" state="O"/>
    <connection from="E_D" to="D_C" fromLane="1" toLane="2" via=":D_0_2" tl="D" linkIndex="2" dir="s" state="O"/>
    <connection from="E_D" to="D_sD" fromLane="1" toLane="0" via=":D_3_0" tl="D" linkIndex="3" dir="l" state="o"/>
    <connection from="E_H" to="H_nH" fromLane="0" toLane="0" via=":H_2_0" tl="H" linkIndex="2" dir="s" state="O"/>
    <connection from="E_H" to="H_G" fromLane="0" toLane="0" via=":H_3_0" tl="H" linkIndex="3" dir="l" state="o"/>
    <connection from="F_B" to="B_A" fromLane="0" toLane="0" via=":B_7_0" tl="B" linkIndex="7" dir="r" state="o"/>
    <connection from="F_B" to="B_C" fromLane="0" toLane="1" via=":B_8_0" tl="B" linkIndex="8" dir="l" state="o"/>
    <connection from="F_B" to="B_C" fromLane="0" toLane="2" via=":B_8_1" tl="B" linkIndex="9" dir="l" state="o"/>
    <connection from="F_G" to="G_C" fromLane="0" toLane="0" via=":G_7_0" tl="G" linkIndex="7" dir="r" state="o"/>
    <connection from="F_G" to="G_H" fromLane="0" toLane="0" via=":G_8_0" tl="G" linkIndex="8" dir="s" state="o"/>
    <connection from="F_G" to="G_nG" fromLane="0" toLane="1" via=":G_9_0" tl="G" linkIndex="9" dir="l" state="o"/>
    <connection from="G_C" to="C_B" fromLane="0" toLane="0" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="G_C" to="C_sC" fromLane="0" toLane="0" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="G_C" to="C_sC" fromLane="1" toLane="1" via=":C_1_1" tl="C" linkIndex="2" dir="s" state="o"/>
    <connection from="G_C" to="C_D" fromLane="1" toLane="1" via=":C_3_0" tl="C" linkIndex="3" dir="l" state="o"/>
    <connection from="G_F" to="F_wF" fromLane="0" toLane="0" via=":F_0_0" tl="F" linkIndex="0" dir="s" state="O"/>
    <connection from="G_F" to="F_B" fromLane="0" toLane="0" via=":F_1_0" tl="F" linkIndex="1" dir="l" state="o"/>
    <connection from="G_H" to="H_E" fromLane="0" toLane="0" via=":H_4_0" tl="H" linkIndex="4" dir="r" state="o"/>
    <connection from="G_H" to="H_nH" fromLane="0" toLane="0" via=":H_5_0" tl="H" linkIndex="5" dir="l" state="o"/>
    <connection from="H_E" to="E_D" fromLane="0" toLane="0" via=":E_11_0" tl="E" linkIndex="11" dir="r" state="o"/>
    <connection from="H_E" to="E_sE" fromLane="0" toLane="0" via=":E_12_0" tl="E" linkIndex="12" dir="s" state="o"/>
    <connection from="H_E" to="E_eE" fromLane="0" toLane="1" via=":E_13_0" tl="E" linkIndex="13" dir="l" state="o"/>
    <connection from="H_G" to="G_nG" fromLane="0" toLane="0" via=":G_0_0" tl="G" linkIndex="0" dir="r" state="o"/>
    <connection from="H_G" to="G_F" fromLane="0" toLane="0" via=":G_1_0" tl="G" linkIndex="1" dir="s" state="o"/>
    <connection from="H_G" to="G_C" fromLane="0" toLane="1" via=":G_2_0" tl="G" linkIndex="2" dir="l" state="o"/>
    <connection from="eE_E" to="E_H" fromLane="0" toLane="0" via=":E_0_0" tl="E" linkIndex="0" dir="r" state="O"/>
    <connection from="eE_E" to="E_D" fromLane="0" toLane="0" via=":E_1_0" tl="E" linkIndex="1" dir="s" state="O"/>
    <connection from="eE_E" to="E_D" fromLane="1" toLane="1" via=":E_1_1" tl="E" linkIndex="2" dir="s" state="O"/>
    <connection from="eE_E" to="E_sE" fromLane="2" toLane="0" via=":E_3_0" tl="E" linkIndex="3" dir="l" state="o"/>
    <connection from="nA_A" to="A_wA" fromLane="0" toLane="0" via=":A_11_0" tl="A" linkIndex="11" dir="r" state="o"/>
    <connection from="nA_A" to="A_sA" fromLane="0" toLane="0" via=":A_12_0" tl="A" linkIndex="12" dir="s" state="o"/>
    <connection from="nA_A" to="A_B" fromLane="0" toLane="1" via=":A_13_0" tl="A" linkIndex="13" dir="l" state="o"/>
    <connection from="nG_G" to="G_F" fromLane="0" toLane="0" via=":G_10_0" tl="G" linkIndex="10" dir="r" state="O"/>
    <connection from="nG_G" to="G_C" fromLane="0" toLane="0" via=":G_11_0" tl="G" linkIndex="11" dir="s" state="O"/>
    <connection from="nG_G" to="G_C" fromLane="1" toLane="1" via=":G_11_1" tl="G" linkIndex="12" dir="s" state="O"/>
    <connection from="nG_G" to="G_H" fromLane="1" toLane="0" via=":G_13_0" tl="G" linkIndex="13" dir="l" state="o"/>
    <connection from="nH_H" to="H_G" fromLane="0" toLane="0" via=":H_0_0" tl="H" linkIndex="0" dir="r" state="O"/>
    <connection from="nH_H" to="H_E" fromLane="0" toLane="0" via=":H_1_0" tl="H" linkIndex="1" dir="s" state="O"/>
    <connection from="sA_A" to="A_B" fromLane="0" toLane="0" via=":A_4_0" tl="A" linkIndex="4" dir="r" state="o"/>
    <connection from="sA_A" to="A_nA" fromLane="0" toLane="0" via=":A_5_0" tl="A" linkIndex="5" dir="s" state="o"/>
    <connection from="sA_A" to="A_wA" fromLane="0" toLane="1" via=":A_6_0" tl="A" linkIndex="6" dir="l" state="o"/>
    <connection from="sC_C" to="C_D" fromLane="0" toLane="0" via=":C_8_0" tl="C" linkIndex="8" dir="r" state="o"/>
    <connection from="sC_C" to="C_G" fromLane="0" toLane="0" via=":C_9_0" tl="C" linkIndex="9" dir="s" state="o"/>
    <connection from="sC_C" to="C_G" fromLane="1" toLane="1" via=":C_9_1" tl="C" linkIndex="10" dir="s" state="o"/>
    <connection from="sC_C" to="C_B" fromLane="2" toLane="1" via=":C_11_0" tl="C" linkIndex="11" dir="l" state="o"/>
    <connection from="sD_D" to="D_E" fromLane="0" toLane="0" via=":D_4_0" tl="D" linkIndex="4" dir="r" state="o"/>
    <connection from="sD_D" to="D_C" fromLane="0" toLane="1" via=":D_5_0" tl="D" linkIndex="5" dir="l" state="o"/>
    <connection from="sD_D" to="D_C" fromLane="0" toLane="2" via=":D_5_1" tl="D" linkIndex="6" dir="l" state="o"/>
    <connection from="sE_E" to="E_eE" fromLane="0" toLane="0" via=":E_4_0" tl="E" linkIndex="4" dir="r" state="o"/>
    <connection from="sE_E" to="E_H" fromLane="0" toLane="0" via=":E_5_0" tl="E" linkIndex="5" dir="s" state="o"/>
    <connection from="sE_E" to="E_D" fromLane="0" toLane="1" via=":E_6_0" tl="E" linkIndex="6" dir="l" state="o"/>
    <connection from="wA_A" to="A_sA" fromLane="0" toLane="0" via=":A_7_0" tl="A" linkIndex="7" dir="r" state="O"/>
    <connection from="wA_A" to="A_B" fromLane="0" toLane="0" via=":A_8_0" tl="A" linkIndex="8" dir="s" state="O"/>
    <connection from="wA_A" to="A_B" fromLane="1" toLane="1" via=":A_8_1" tl="A" linkIndex="9" dir="s" state="O"/>
    <connection from="wA_A" to="A_nA" fromLane="2" toLane="0" via=":A_10_0" tl="A" linkIndex="10" dir="l" state="o"/>
    <connection from="wF_F" to="F_B" fromLane="0" toLane="0" via=":F_4_0" tl="F" linkIndex="4" dir="r" state="O"/>
    <connection from="wF_F" to="F_G" fromLane="0" toLane="0" via=":F_5_0" tl="F" linkIndex="5" dir="s" state="O"/>

    <connection from=":A_0" to="A_nA" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_1" to="A_wA" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_1" to="A_wA" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_3" to="A_sA" fromLane="0" toLane="0" via=":A_14_0" dir="l" state="m"/>
    <connection from=":A_14" to="A_sA" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_4" to="A_B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_5" to="A_nA" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_6" to="A_wA" fromLane="0" toLane="1" via=":A_15_0" dir="l" state="m"/>
    <connection from=":A_15" to="A_wA" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A_7" to="A_sA" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_8" to="A_B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_8" to="A_B" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_10" to="A_nA" fromLane="0" toLane="0" via=":A_16_0" dir="l" state="m"/>
    <connection from=":A_16" to="A_nA" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_11" to="A_wA" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_12" to="A_sA" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_13" to="A_B" fromLane="0" toLane="1" via=":A_17_0" dir="l" state="m"/>
    <connection from=":A_17" to="A_B" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B_0" to="B_F" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_1" to="B_A" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_1" to="B_A" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_3" to="B_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_3" to="B_C" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_3" to="B_C" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B_6" to="B_F" fromLane="0" toLane="0" via=":B_10_0" dir="l" state="m"/>
    <connection from=":B_10" to="B_F" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_7" to="B_A" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_8" to="B_C" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B_8" to="B_C" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C_0" to="C_B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C_sC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="C_sC" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_3" to="C_D" fromLane="0" toLane="1" via=":C_16_0" dir="l" state="m"/>
    <connection from=":C_16" to="C_D" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_4" to="C_G" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="C_B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="C_B" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_7" to="C_sC" fromLane="0" toLane="1" via=":C_17_0" dir="l" state="m"/>
    <connection from=":C_17" to="C_sC" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_8" to="C_D" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_9" to="C_G" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_9" to="C_G" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="C_B" fromLane="0" toLane="1" via=":C_18_0" dir="l" state="m"/>
    <connection from=":C_18" to="C_B" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_12" to="C_sC" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_13" to="C_D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_13" to="C_D" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_15" to="C_G" fromLane="0" toLane="1" via=":C_19_0" dir="l" state="m"/>
    <connection from=":C_19" to="C_G" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D_0" to="D_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_0" to="D_C" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D_0" to="D_C" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D_3" to="D_sD" fromLane="0" toLane="0" via=":D_10_0" dir="l" state="m"/>
    <connection from=":D_10" to="D_sD" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D_4" to="D_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D_5" to="D_C" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D_5" to="D_C" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":D_7" to="D_sD" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D_8" to="D_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_8" to="D_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E_0" to="E_H" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_1" to="E_D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_1" to="E_D" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E_3" to="E_sE" fromLane="0" toLane="0" via=":E_14_0" dir="l" state="m"/>
    <connection from=":E_14" to="E_sE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E_4" to="E_eE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_5" to="E_H" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_6" to="E_D" fromLane="0" toLane="1" via=":E_15_0" dir="l" state="m"/>
    <connection from=":E_15" to="E_D" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E_7" to="E_sE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_8" to="E_eE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_8" to="E_eE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E_10" to="E_H" fromLane="0" toLane="0" via=":E_16_0" dir="l" state="m"/>
    <connection from=":E_16" to="E_H" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E_11" to="E_D" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_12" to="E_sE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_13" to="E_eE" fromLane="0" toLane="1" via=":E_17_0" dir="l" state="m"/>
    <connection from=":E_17" to="E_eE" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F_0" to="F_wF" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F_1" to="F_B" fromLane="0" toLane="0" via=":F_6_0" dir="l" state="m"/>
    <connection from=":F_6" to="F_B" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F_2" to="F_G" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F_3" to="F_wF" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F_4" to="F_B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F_5" to="F_G" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G_0" to="G_nG" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G_1" to="G_F" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G_2" to="G_C" fromLane="0" toLane="1" via=":G_14_0" dir="l" state="m"/>
    <connection from=":G_14" to="G_C" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G_3" to="G_H" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G_4" to="G_nG" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G_4" to="G_nG" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G_6" to="G_F" fromLane="0" toLane="0" via=":G_15_0" dir="l" state="m"/>
    <connection from=":G_15" to="G_F" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G_7" to="G_C" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G_8" to="G_H" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G_9" to="G_nG" fromLane="0" toLane="1" via=":G_16_0" dir="l" state="m"/>
    <connection from=":G_16" to="G_nG" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G_10" to="G_F" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G_11" to="G_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G_11" to="G_C" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G_13" to="G_H" fromLane="0" toLane="0" via=":G_17_0" dir="l" state="m"/>
    <connection from=":G_17" to="G_H" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H_0" to="H_G" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H_1" to="H_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H_2" to="H_nH" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H_3" to="H_G" fromLane="0" toLane="0" via=":H_6_0" dir="l" state="m"/>
    <connection from=":H_6" to="H_G" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H_4" to="H_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H_5" to="H_nH" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
