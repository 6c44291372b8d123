<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<ndm>
    <oem id="CCSDS_OEM_VERS" version="2.0">
        <header>
            <CREATION_DATE>2021-351T18:28:50.585Z</CREATION_DATE>
            <ORIGINATOR>JSC</ORIGINATOR>
        </header>
        <body>
            <segment>
                <metadata>
                    <OBJECT_NAME>ISS</OBJECT_NAME>
                    <OBJECT_ID>1998-067-A</OBJECT_ID>
                    <CENTER_NAME>EARTH</CENTER_NAME>
                    <REF_FRAME>EME2000</REF_FRAME>
                    <TIME_SYSTEM>UTC</TIME_SYSTEM>
                    <START_TIME>2021-351T12:00:00.000Z</START_TIME>
                    <STOP_TIME>2022-001T12:00:00.000Z</STOP_TIME>
                </metadata>
                <data>
                    <COMMENT>Units are in kg and m^2</COMMENT>
                    <COMMENT>MASS=454862.00</COMMENT>
                    <COMMENT>DRAG_AREA=1439.70</COMMENT>
                    <COMMENT>DRAG_COEFF=1.30</COMMENT>
                    <COMMENT>SOLAR_RAD_AREA=0.00</COMMENT>
                    <COMMENT>SOLAR_RAD_COEFF=0.00</COMMENT>
                    <COMMENT>Orbits start at the ascending node epoch </COMMENT>
                    <COMMENT>ISS first asc. node: EPOCH = 2021-12-17T12:43:00.355 $ ORBIT = 3700 $ LAN(DEG) = -120.97174</COMMENT>
                    <COMMENT>ISS last asc. node : EPOCH = 2022-01-01T11:50:49.123 $ ORBIT = 3932 $ LAN(DEG) = 163.26728</COMMENT>
                    <COMMENT>Begin sequence of events</COMMENT>
                    <COMMENT>TRAJECTORY EVENT SUMMARY:</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT>|       EVENT        |       TIG        | ORB |   DV    |   HA    |   HP    |</COMMENT>
                    <COMMENT>|                    |       GMT        |     |   M/S   |   KM    |   KM    |</COMMENT>
                    <COMMENT>|                    |                  |     |  (F/S)  |  (NM)   |  (NM)   |</COMMENT>
                    <COMMENT>=============================================================================</COMMENT>
                    <COMMENT> 66S Undock            353:23:50:30.000             0.0     424.7     414.1</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.3)   (223.6)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> SpX-24 launch         355:10:06:28.000             0.0     424.9     414.0</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.4)   (223.6)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> SpX-24 Docking        356:09:25:08.000             0.0     425.0     413.7</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.5)   (223.4)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> 6R-PAO Undock         356:23:03:00.000             0.0     425.2     413.4</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.6)   (223.2)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> GMT 358 Deboost       358:01:18:00.000             1.1     425.5     413.2</COMMENT>
                    <COMMENT>                                                   (3.6)   (229.8)   (223.1)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT>=============================================================================</COMMENT>
                    <COMMENT>End sequence of events</COMMENT>
                    <stateVector>
                        <EPOCH>2021-351T12:00:00.000Z</EPOCH>
                        <X units="km">6440.6730088894001</X>
                        <Y units="km">-1789.16058162535</Y>
                        <Z units="km">-1256.6310900307999</Z>
                        <X_DOT units="km/s">0.23702244500986</X_DOT>
                        <Y_DOT units="km/s">4.9447375731792196</Y_DOT>
                        <Z_DOT units="km/s">-5.8406582481715796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:04:00.000Z</EPOCH>
                        <X units="km">6263.1215327580003</X>
                        <Y units="km">-551.88058520276002</Y>
                        <Z units="km">-2595.6152011621898</Z>
                        <X_DOT units="km/s">-1.70728966886241</X_DOT>
                        <Y_DOT units="km/s">5.3030575936229001</Y_DOT>
                        <Z_DOT units="km/s">-5.249465091816</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:08:00.000Z</EPOCH>
                        <X units="km">5631.2673306178003</X>
                        <Y units="km">725.44454332288694</Y>
                        <Z units="km">-3745.8176364092401</Z>
                        <X_DOT units="km/s">-3.52577494083183</X_DOT>
                        <Y_DOT units="km/s">5.2765453090582897</Y_DOT>
                        <Z_DOT units="km/s">-4.2772389781482403</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:12:00.000Z</EPOCH>
                        <X units="km">4591.38484814802</X>
                        <Y units="km">1950.2200927879301</Y>
                        <Z units="km">-4623.8637733125397</Z>
                        <X_DOT units="km/s">-5.0869740224058502</X_DOT>
                        <Y_DOT units="km/s">4.86794186000854</Y_DOT>
                        <Z_DOT units="km/s">-2.9954167516219798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:16:00.000Z</EPOCH>
                        <X units="km">3219.1404665816899</X>
                        <Y units="km">3033.8371631157502</Y>
                        <Z units="km">-5166.2692333710502</Z>
                        <X_DOT units="km/s">-6.2788172693864901</X_DOT>
                        <Y_DOT units="km/s">4.10742922737876</Y_DOT>
                        <Z_DOT units="km/s">-1.49723991725488</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:20:00.000Z</EPOCH>
                        <X units="km">1614.00625026686</X>
                        <Y units="km">3897.9795842941598</Y>
                        <Z units="km">-5333.8651721301003</Z>
                        <X_DOT units="km/s">-7.0160746395582301</X_DOT>
                        <Y_DOT units="km/s">3.05003534453378</Y_DOT>
                        <Z_DOT units="km/s">0.10910968685593</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:24:00.000Z</EPOCH>
                        <X units="km">-107.88098127355801</X>
                        <Y units="km">4480.1319659091296</Y>
                        <Z units="km">-5114.4911603082301</Z>
                        <X_DOT units="km/s">-7.2458514836802204</X_DOT>
                        <Y_DOT units="km/s">1.7716396040389899</Y_DOT>
                        <Z_DOT units="km/s">1.70803877420817</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:28:00.000Z</EPOCH>
                        <X units="km">-1821.93635993352</X>
                        <Y units="km">4737.9856534888804</Y>
                        <Z units="km">-4523.8399597341604</Z>
                        <X_DOT units="km/s">-6.9510508835459204</X_DOT>
                        <Y_DOT units="km/s">0.36380564668172999</Y_DOT>
                        <Z_DOT units="km/s">3.1843256395390598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:32:00.000Z</EPOCH>
                        <X units="km">-3403.9303162408701</X>
                        <Y units="km">4652.4927303247196</Y>
                        <Z units="km">-3604.4310495468499</Z>
                        <X_DOT units="km/s">-6.1517890229476002</X_DOT>
                        <Y_DOT units="km/s">-1.0722549054391199</Y_DOT>
                        <Z_DOT units="km/s">4.4309383972438301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:36:00.000Z</EPOCH>
                        <X units="km">-4738.8740467303896</X>
                        <Y units="km">4229.3793045704897</Y>
                        <Z units="km">-2422.7228906819901</Z>
                        <X_DOT units="km/s">-4.9046284549898598</X_DOT>
                        <Y_DOT units="km/s">-2.4325209086125601</Y_DOT>
                        <Z_DOT units="km/s">5.3566461685544997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:40:00.000Z</EPOCH>
                        <X units="km">-5729.4195216972003</X>
                        <Y units="km">3498.9244682130402</Y>
                        <Z units="km">-1064.4699132390799</Z>
                        <X_DOT units="km/s">-3.29922356888471</X_DOT>
                        <Y_DOT units="km/s">-3.61767281003136</Y_DOT>
                        <Z_DOT units="km/s">5.8929404023531298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:44:00.000Z</EPOCH>
                        <X units="km">-6303.1288046058198</X>
                        <Y units="km">2513.9268706036</Y>
                        <Z units="km">371.43157035256797</Z>
                        <X_DOT units="km/s">-1.4522869534596901</X_DOT>
                        <Y_DOT units="km/s">-4.5405873872998903</Y_DOT>
                        <Z_DOT units="km/s">5.9995976266774997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:48:00.000Z</EPOCH>
                        <X units="km">-6417.9897391982904</X>
                        <Y units="km">1345.92787613667</Y>
                        <Z units="km">1780.2095916999799</Z>
                        <X_DOT units="km/s">0.50097702180184001</X_DOT>
                        <Y_DOT units="km/s">-5.1332606169167798</Y_DOT>
                        <Z_DOT units="km/s">5.66826339021737</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:52:00.000Z</EPOCH>
                        <X units="km">-6065.6164268128296</X>
                        <Y units="km">79.936044680036403</Y>
                        <Z units="km">3059.02080733601</Z>
                        <X_DOT units="km/s">2.4173839485246198</X_DOT>
                        <Y_DOT units="km/s">-5.3521858074689996</Y_DOT>
                        <Z_DOT units="km/s">4.9232455896126197</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T12:56:00.000Z</EPOCH>
                        <X units="km">-5271.8464006860604</X>
                        <Y units="km">-1191.88393121229</Y>
                        <Z units="km">4114.6022631364604</Z>
                        <X_DOT units="km/s">4.1567497782682503</X_DOT>
                        <Y_DOT units="km/s">-5.1816149267185203</Y_DOT>
                        <Z_DOT units="km/s">3.8195369489506898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:00:00.000Z</EPOCH>
                        <X units="km">-4094.72039058581</X>
                        <Y units="km">-2377.0465543983501</Y>
                        <Z units="km">4870.1431675323602</Z>
                        <X_DOT units="km/s">5.5925880283284197</X_DOT>
                        <Y_DOT units="km/s">-4.6345559386941204</Y_DOT>
                        <Z_DOT units="km/s">2.4382988916185901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:04:00.000Z</EPOCH>
                        <X units="km">-2620.0612149441099</X>
                        <Y units="km">-3389.5089459404298</Y>
                        <Z units="km">5270.82365018174</Z>
                        <X_DOT units="km/s">6.6212145072248303</X_DOT>
                        <Y_DOT units="km/s">-3.75127663621595</Y_DOT>
                        <Z_DOT units="km/s">0.88044283451481997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:08:00.000Z</EPOCH>
                        <X units="km">-955.12417793375403</X>
                        <Y units="km">-4155.8463688031497</Y>
                        <Z units="km">5287.66716903421</Z>
                        <X_DOT units="km/s">7.1686678661038803</X_DOT>
                        <Y_DOT units="km/s">-2.5959917676389899</Y_DOT>
                        <Z_DOT units="km/s">-0.74087035865008</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:12:00.000Z</EPOCH>
                        <X units="km">779.15608331100304</X>
                        <Y units="km">-4620.4787526951204</Y>
                        <Z units="km">4919.5430866031602</Z>
                        <X_DOT units="km/s">7.1955897816737897</X_DOT>
                        <Y_DOT units="km/s">-1.25233121036496</Y_DOT>
                        <Z_DOT units="km/s">-2.3081005280624498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:16:00.000Z</EPOCH>
                        <X units="km">2456.8578600117899</X>
                        <Y units="km">-4749.6481303048004</Y>
                        <Z units="km">4193.2283315802297</Z>
                        <X_DOT units="km/s">6.7000068553205301</X_DOT>
                        <Y_DOT units="km/s">0.18256707386498</Y_DOT>
                        <Z_DOT units="km/s">-3.7076036337258</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:20:00.000Z</EPOCH>
                        <X units="km">3956.11178786045</X>
                        <Y units="km">-4533.8651427128198</Y>
                        <Z units="km">3161.50974462878</Z>
                        <X_DOT units="km/s">5.7175244955184699</X_DOT>
                        <Y_DOT units="km/s">1.6047530462261199</Y_DOT>
                        <Z_DOT units="km/s">-4.8375524153577203</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:24:00.000Z</EPOCH>
                        <X units="km">5167.9234377828498</X>
                        <Y units="km">-3988.6781217684602</Y>
                        <Z units="km">1899.44302681721</Z>
                        <X_DOT units="km/s">4.3192484957793704</X_DOT>
                        <Y_DOT units="km/s">2.9108124403019699</Y_DOT>
                        <Z_DOT units="km/s">-5.6153627678999003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:28:00.000Z</EPOCH>
                        <X units="km">6004.1694872881999</X>
                        <Y units="km">-3153.6318849508002</Y>
                        <Z units="km">498.95096930955299</Z>
                        <X_DOT units="km/s">2.6069922356241602</X_DOT>
                        <Y_DOT units="km/s">4.00542818344198</Y_DOT>
                        <Z_DOT units="km/s">-5.9839953150868403</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:32:00.000Z</EPOCH>
                        <X units="km">6404.1406043800298</X>
                        <Y units="km">-2089.4388617456898</Y>
                        <Z units="km">-937.90469205916895</Z>
                        <X_DOT units="km/s">0.70594969761056003</X_DOT>
                        <Y_DOT units="km/s">4.8086974161231799</Y_DOT>
                        <Z_DOT units="km/s">-5.9165886122534097</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:36:00.000Z</EPOCH>
                        <X units="km">6339.0272444271404</X>
                        <Y units="km">-873.49884867333503</Y>
                        <Z units="km">-2306.47513289065</Z>
                        <X_DOT units="km/s">-1.2449577312136699</X_DOT>
                        <Y_DOT units="km/s">5.2623200610538303</Y_DOT>
                        <Z_DOT units="km/s">-5.4185459342031503</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:40:00.000Z</EPOCH>
                        <X units="km">5813.9629576009502</X>
                        <Y units="km">405.83277166611998</Y>
                        <Z units="km">-3507.2454501750499</Z>
                        <X_DOT units="km/s">-3.1035940611270201</X_DOT>
                        <Y_DOT units="km/s">5.33386142826925</Y_DOT>
                        <Z_DOT units="km/s">-4.5269491879638402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:44:00.000Z</EPOCH>
                        <X units="km">4867.4984290279699</X>
                        <Y units="km">1655.7618288030901</Y>
                        <Z units="km">-4453.1168792502904</Z>
                        <X_DOT units="km/s">-4.7353599871371701</X_DOT>
                        <Y_DOT units="km/s">5.0189295215226704</Y_DOT>
                        <Z_DOT units="km/s">-3.3074592082725598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:48:00.000Z</EPOCH>
                        <X units="km">3568.59450281606</X>
                        <Y units="km">2785.8120706545701</Y>
                        <Z units="km">-5075.6635966866197</Z>
                        <X_DOT units="km/s">-6.0229204655909401</X_DOT>
                        <Y_DOT units="km/s">4.3410270455317104</Y_DOT>
                        <Z_DOT units="km/s">-1.8489963423534499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:52:00.000Z</EPOCH>
                        <X units="km">2011.48552883199</X>
                        <Y units="km">3714.2985134569999</Y>
                        <Z units="km">-5329.9315537600696</Z>
                        <X_DOT units="km/s">-6.8741671438108201</X_DOT>
                        <Y_DOT units="km/s">3.3494083411825599</Y_DOT>
                        <Z_DOT units="km/s">-0.25704269482728997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:56:00.000Z</EPOCH>
                        <X units="km">308.86780828303802</X>
                        <Y units="km">4374.0847317883899</Y>
                        <Z units="km">-5197.5278247815704</Z>
                        <X_DOT units="km/s">-7.2281690044634503</X_DOT>
                        <Y_DOT units="km/s">2.1153227379565802</Y_DOT>
                        <Z_DOT units="km/s">1.3538154830270701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:00:00.000Z</EPOCH>
                        <X units="km">-1416.0875982693301</X>
                        <Y units="km">4717.2963207478697</Y>
                        <Z units="km">-4687.8835265895896</Z>
                        <X_DOT units="km/s">-7.0590626805322598</X_DOT>
                        <Y_DOT units="km/s">0.72715023320584005</Y_DOT>
                        <Z_DOT units="km/s">2.86759991842567</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:04:00.000Z</EPOCH>
                        <X units="km">-3038.4247543288202</X>
                        <Y units="km">4718.7507066480603</Y>
                        <Z units="km">-3837.6460948063</Z>
                        <X_DOT units="km/s">-6.3779766272420302</X_DOT>
                        <Y_DOT units="km/s">-0.71543972956513002</Y_DOT>
                        <Z_DOT units="km/s">4.1747732170282204</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:08:00.000Z</EPOCH>
                        <X units="km">-4440.3024299178096</X>
                        <Y units="km">4377.8828469794198</Y>
                        <Z units="km">-2708.2173591597102</Z>
                        <X_DOT units="km/s">-5.2328647031428899</X_DOT>
                        <Y_DOT units="km/s">-2.1081517434285701</Y_DOT>
                        <Z_DOT units="km/s">5.1798493805576697</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:12:00.000Z</EPOCH>
                        <X units="km">-5519.5679825710804</X>
                        <Y units="km">3718.9758436218699</Y>
                        <Z units="km">-1381.4940027569601</Z>
                        <X_DOT units="km/s">-3.7058198862063501</X_DOT>
                        <Y_DOT units="km/s">-3.3494861077524001</Y_DOT>
                        <Z_DOT units="km/s">5.8086440041615397</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:16:00.000Z</EPOCH>
                        <X units="km">-6197.34583674645</X>
                        <Y units="km">2789.57620630465</Y>
                        <Z units="km">45.987665116183699</Z>
                        <X_DOT units="km/s">-1.90759674689432</X_DOT>
                        <Y_DOT units="km/s">-4.3483258938300002</Y_DOT>
                        <Z_DOT units="km/s">6.0141853135079497</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:20:00.000Z</EPOCH>
                        <X units="km">-6424.0099331908004</X>
                        <Y units="km">1657.13130510115</Y>
                        <Z units="km">1470.1055464356</Z>
                        <X_DOT units="km/s">0.030323947292639999</X_DOT>
                        <Y_DOT units="km/s">-5.0310571543303499</Y_DOT>
                        <Z_DOT units="km/s">5.7807181283321603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:24:00.000Z</EPOCH>
                        <X units="km">-6182.9862049942203</X>
                        <Y units="km">404.04621114618698</Y>
                        <Z units="km">2786.8910581453201</Z>
                        <X_DOT units="km/s">1.96581353063049</X_DOT>
                        <Y_DOT units="km/s">-5.34749014321247</Y_DOT>
                        <Z_DOT units="km/s">5.1252894861723304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:28:00.000Z</EPOCH>
                        <X units="km">-5491.9757277949302</X>
                        <Y units="km">-878.45098223739399</Y>
                        <Z units="km">3900.2853497127298</Z>
                        <X_DOT units="km/s">3.7572305356776599</X_DOT>
                        <Y_DOT units="km/s">-5.2747254595479101</Y_DOT>
                        <Z_DOT units="km/s">4.0962891104451504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:32:00.000Z</EPOCH>
                        <X units="km">-4401.5318506251297</X>
                        <Y units="km">-2097.0726213436501</Y>
                        <Z units="km">4729.2224776420098</Z>
                        <X_DOT units="km/s">5.2741331474352702</X_DOT>
                        <Y_DOT units="km/s">-4.8185354633974802</Y_DOT>
                        <Z_DOT units="km/s">2.7694202929979999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:36:00.000Z</EPOCH>
                        <X units="km">-2991.2141531488601</X>
                        <Y units="km">-3163.30587313249</Y>
                        <Z units="km">5213.5102852633099</Z>
                        <X_DOT units="km/s">6.4067152674505996</X_DOT>
                        <Y_DOT units="km/s">-4.0126572603724604</Y_DOT>
                        <Z_DOT units="km/s">1.24180828919686</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:40:00.000Z</EPOCH>
                        <X units="km">-1363.65620042713</X>
                        <Y units="km">-3999.8203094748901</Y>
                        <Z units="km">5318.1049867838501</Z>
                        <X_DOT units="km/s">7.0735740196774897</X_DOT>
                        <Y_DOT units="km/s">-2.9158695268613002</Y_DOT>
                        <Z_DOT units="km/s">-0.37542092137018002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:44:00.000Z</EPOCH>
                        <X units="km">362.91425940347199</X>
                        <Y units="km">-4545.9580905898201</Y>
                        <Z units="km">5035.5175681290102</Z>
                        <X_DOT units="km/s">7.2268267035122404</X_DOT>
                        <Y_DOT units="km/s">-1.60753165517486</Y_DOT>
                        <Z_DOT units="km/s">-1.96509394219308</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:48:00.000Z</EPOCH>
                        <X units="km">2063.1379344189299</X>
                        <Y units="km">-4762.0550769950496</Y>
                        <Z units="km">4386.3106394123097</Z>
                        <X_DOT units="km/s">6.8553190913180204</X_DOT>
                        <Y_DOT units="km/s">-0.18222949073292999</Y_DOT>
                        <Z_DOT units="km/s">-3.4119646805575501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:52:00.000Z</EPOCH>
                        <X units="km">3613.5235546020899</X>
                        <Y units="km">-4632.3233736293896</Y>
                        <Z units="km">3417.6620752796698</Z>
                        <X_DOT units="km/s">5.9857191589998298</X_DOT>
                        <Y_DOT units="km/s">1.2568365088559501</Y_DOT>
                        <Z_DOT units="km/s">-4.6108315278517296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:56:00.000Z</EPOCH>
                        <X units="km">4901.3764550222804</X>
                        <Y units="km">-4166.0546181106902</Y>
                        <Z units="km">2200.0200073637998</Z>
                        <X_DOT units="km/s">4.6808593373390002</X_DOT>
                        <Y_DOT units="km/s">2.6051056428861701</Y_DOT>
                        <Z_DOT units="km/s">-5.4741610334532496</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:00:00.000Z</EPOCH>
                        <X units="km">5833.0383195680997</X>
                        <Y units="km">-3397.0396303317798</Y>
                        <Z units="km">822.04924923528097</Z>
                        <X_DOT units="km/s">3.0356305448505601</X_DOT>
                        <Y_DOT units="km/s">3.7642505251376299</Y_DOT>
                        <Z_DOT units="km/s">-5.93867281028328</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:04:00.000Z</EPOCH>
                        <X units="km">6340.8240000522401</X>
                        <Y units="km">-2381.17013785875</Y>
                        <Z units="km">-615.83180916441302</Z>
                        <X_DOT units="km/s">1.17025206101693</X_DOT>
                        <Y_DOT units="km/s">4.64963253578882</Y_DOT>
                        <Z_DOT units="km/s">-5.9703820543389696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:08:00.000Z</EPOCH>
                        <X units="km">6388.04196774706</X>
                        <Y units="km">-1192.33762579008</Y>
                        <Z units="km">-2008.86992496378</Z>
                        <X_DOT units="km/s">-0.77889023108931998</X_DOT>
                        <Y_DOT units="km/s">5.1968413216814202</Y_DOT>
                        <Z_DOT units="km/s">-5.5673702905559503</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:12:00.000Z</EPOCH>
                        <X units="km">5971.6425839787498</X>
                        <Y units="km">83.040259455419204</Y>
                        <Z units="km">-3255.72409053007</Z>
                        <X_DOT units="km/s">-2.6696331108476001</X_DOT>
                        <Y_DOT units="km/s">5.3665633049679098</Y_DOT>
                        <Z_DOT units="km/s">-4.7597776564123997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:16:00.000Z</EPOCH>
                        <X units="km">5122.2986437322197</X>
                        <Y units="km">1352.4131785489301</Y>
                        <Z units="km">-4265.8981902754003</Z>
                        <X_DOT units="km/s">-4.3648718599566498</X_DOT>
                        <Y_DOT units="km/s">5.1472411534851199</Y_DOT>
                        <Z_DOT units="km/s">-3.6071966017541599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:20:00.000Z</EPOCH>
                        <X units="km">3901.97684451124</X>
                        <Y units="km">2523.8525897219301</Y>
                        <Z units="km">-4966.2681591352903</Z>
                        <X_DOT units="km/s">-5.7424940219703</X_DOT>
                        <Y_DOT units="km/s">4.5555128823098796</Y_DOT>
                        <Z_DOT units="km/s">-2.1938429737004399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:24:00.000Z</EPOCH>
                        <X units="km">2399.28398459135</X>
                        <Y units="km">3512.6561754125601</Y>
                        <Z units="km">-5306.2431920257004</Z>
                        <X_DOT units="km/s">-6.7038424243169299</X_DOT>
                        <Y_DOT units="km/s">3.63452389154584</Y_DOT>
                        <Z_DOT units="km/s">-0.62210912634210003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:28:00.000Z</EPOCH>
                        <X units="km">723.02722101239601</X>
                        <Y units="km">4247.3393694441702</Y>
                        <Z units="km">-5261.2620317819701</Z>
                        <X_DOT units="km/s">-7.1801580636600004</X_DOT>
                        <Y_DOT units="km/s">2.45059753577475</Y_DOT>
                        <Z_DOT units="km/s">0.99475351556658997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:32:00.000Z</EPOCH>
                        <X units="km">-1005.53491076066</X>
                        <Y units="km">4674.6588576734803</Y>
                        <Z units="km">-4834.4707766908796</Z>
                        <X_DOT units="km/s">-7.1369888764853604</X_DOT>
                        <Y_DOT units="km/s">1.0885520734935199</Y_DOT>
                        <Z_DOT units="km/s">2.5404058706699701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:36:00.000Z</EPOCH>
                        <X units="km">-2661.2444089309702</X>
                        <Y units="km">4763.3934613424099</Y>
                        <Z units="km">-4056.52927673354</Z>
                        <X_DOT units="km/s">-6.5765255201598301</X_DOT>
                        <Y_DOT units="km/s">-0.35391688886354999</Y_DOT>
                        <Z_DOT units="km/s">3.9031958343675801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:40:00.000Z</EPOCH>
                        <X units="km">-4123.9247590454597</X>
                        <Y units="km">4506.6706554208104</Y>
                        <Z units="km">-2983.5607590504601</Z>
                        <X_DOT units="km/s">-5.5379556156871699</X_DOT>
                        <Y_DOT units="km/s">-1.7727598995973</Y_DOT>
                        <Z_DOT units="km/s">4.9838446199875897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:44:00.000Z</EPOCH>
                        <X units="km">-5287.0634444708003</X>
                        <Y units="km">3922.6398262468601</Y>
                        <Z units="km">-1693.2938881919599</Z>
                        <X_DOT units="km/s">-4.0954127698868001</X_DOT>
                        <Y_DOT units="km/s">-3.0647487105053099</Y_DOT>
                        <Z_DOT units="km/s">5.70273984229798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:48:00.000Z</EPOCH>
                        <X units="km">-6065.7011064615599</X>
                        <Y units="km">3053.3618128889502</Y>
                        <Z units="km">-279.55545916497499</Z>
                        <X_DOT units="km/s">-2.3533588528448002</X_DOT>
                        <Y_DOT units="km/s">-4.1351459458553599</Y_DOT>
                        <Z_DOT units="km/s">6.0062987323534101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:52:00.000Z</EPOCH>
                        <X units="km">-6402.85341780401</X>
                        <Y units="km">1961.86023620482</Y>
                        <Z units="km">1154.5774998220099</Z>
                        <X_DOT units="km/s">-0.43897356271877003</X_DOT>
                        <Y_DOT units="km/s">-4.9051539538231097</Y_DOT>
                        <Z_DOT units="km/s">5.8715549837716097</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:56:00.000Z</EPOCH>
                        <X units="km">-6273.8424732712901</X>
                        <Y units="km">727.52683231491994</Y>
                        <Z units="km">2504.4111440732599</Z>
                        <X_DOT units="km/s">1.50741335724545</X_DOT>
                        <Y_DOT units="km/s">-5.31807468634352</Y_DOT>
                        <Z_DOT units="km/s">5.3081397523637399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:00:00.000Z</EPOCH>
                        <X units="km">-5688.1675586484198</X>
                        <Y units="km">-559.76428077637001</Y>
                        <Z units="km">3671.44028534465</Z>
                        <X_DOT units="km/s">3.34319162854068</X_DOT>
                        <Y_DOT units="km/s">-5.3438197681416399</Y_DOT>
                        <Z_DOT units="km/s">4.3576317869877101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:04:00.000Z</EPOCH>
                        <X units="km">-4688.7188704726595</X>
                        <Y units="km">-1806.3447571100201</Y>
                        <Z units="km">4570.6517634924103</Z>
                        <X_DOT units="km/s">4.9344954651537902</X_DOT>
                        <Y_DOT units="km/s">-4.9809951904825498</Y_DOT>
                        <Z_DOT units="km/s">3.0901032707604301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:08:00.000Z</EPOCH>
                        <X units="km">-3348.4610216013398</X>
                        <Y units="km">-2921.6428602178698</Y>
                        <Z units="km">5136.7118178146602</Z>
                        <X_DOT units="km/s">6.1660451836484098</X_DOT>
                        <Y_DOT units="km/s">-4.2565534559535898</Y_DOT>
                        <Z_DOT units="km/s">1.5983847540321701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:12:00.000Z</EPOCH>
                        <X units="km">-1764.9860253182301</X>
                        <Y units="km">-3824.7388577710399</Y>
                        <Z units="km">5328.6147509800303</Z>
                        <X_DOT units="km/s">6.9490856277643296</X_DOT>
                        <Y_DOT units="km/s">-3.2234559362153199</Y_DOT>
                        <Z_DOT units="km/s">-0.0088432177417099994</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:16:00.000Z</EPOCH>
                        <X units="km">-53.367391271285598</X>
                        <Y units="km">-4450.1585501415902</Y>
                        <Z units="km">5132.5537325264604</Z>
                        <X_DOT units="km/s">7.2274877893642202</X_DOT>
                        <Y_DOT units="km/s">-1.9566223863538701</Y_DOT>
                        <Z_DOT units="km/s">-1.61499750224144</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:20:00.000Z</EPOCH>
                        <X units="km">1662.13183890247</X>
                        <Y units="km">-4752.5099484899301</Y>
                        <Z units="km">4562.8302319589702</Z>
                        <X_DOT units="km/s">6.9811976674082503</X_DOT>
                        <Y_DOT units="km/s">-0.54754766122613996</Y_DOT>
                        <Z_DOT units="km/s">-3.1037483227757399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:24:00.000Z</EPOCH>
                        <X units="km">3256.9359111417998</X>
                        <Y units="km">-4709.7500555860597</Y>
                        <Z units="km">3660.8395621825498</Z>
                        <X_DOT units="km/s">6.2277472089281796</X_DOT>
                        <Y_DOT units="km/s">0.90180751025580996</Y_DOT>
                        <Z_DOT units="km/s">-4.3669678979401096</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:28:00.000Z</EPOCH>
                        <X units="km">4615.1381950412697</X>
                        <Y units="km">-4324.8529984961597</Y>
                        <Z units="km">2492.1639252336199</Z>
                        <X_DOT units="km/s">5.0215043404799804</X_DOT>
                        <Y_DOT units="km/s">2.2861849132323302</Y_DOT>
                        <Z_DOT units="km/s">-5.3124846260057401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:32:00.000Z</EPOCH>
                        <X units="km">5637.9686993472797</X>
                        <Y units="km">-3625.6806947062601</Y>
                        <Z units="km">1141.87840480976</Z>
                        <X_DOT units="km/s">3.4500644636993401</X_DOT>
                        <Y_DOT units="km/s">3.5047188511615102</Y_DOT>
                        <Z_DOT units="km/s">-5.8710608264774802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:36:00.000Z</EPOCH>
                        <X units="km">6251.0809809382699</X>
                        <Y units="km">-2663.0247186634701</Y>
                        <Z units="km">-291.62816010523898</Z>
                        <X_DOT units="km/s">1.6281490803718901</X_DOT>
                        <Y_DOT units="km/s">4.4684238250078101</Y_DOT>
                        <Z_DOT units="km/s">-6.0017449602852597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:40:00.000Z</EPOCH>
                        <X units="km">6410.0813052162503</X>
                        <Y units="km">-1506.90549948949</Y>
                        <Z units="km">-1703.9001894319799</Z>
                        <X_DOT units="km/s">-0.31097515762048999</X_DOT>
                        <Y_DOT units="km/s">5.1070914374058702</Y_DOT>
                        <Z_DOT units="km/s">-5.6952802450204496</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:44:00.000Z</EPOCH>
                        <X units="km">6103.7651751227804</X>
                        <Y units="km">-241.384502007257</Y>
                        <Z units="km">-2992.15244927705</Z>
                        <X_DOT units="km/s">-2.2257755177340299</X_DOT>
                        <Y_DOT units="km/s">5.3746350590456897</Y_DOT>
                        <Z_DOT units="km/s">-4.9747095049538004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:48:00.000Z</EPOCH>
                        <X units="km">5354.8167777267699</X>
                        <Y units="km">1041.65665892576</Y>
                        <Z units="km">-4062.82808042228</Z>
                        <X_DOT units="km/s">-3.9771602754458701</X_DOT>
                        <Y_DOT units="km/s">5.2523483567421998</Y_DOT>
                        <Z_DOT units="km/s">-3.8933515084625601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:52:00.000Z</EPOCH>
                        <X units="km">4217.9641044408399</X>
                        <Y units="km">2249.2570182351901</Y>
                        <Z units="km">-4838.3804892529997</Z>
                        <X_DOT units="km/s">-5.4388165871508898</X_DOT>
                        <Y_DOT units="km/s">4.7498978758932502</Y_DOT>
                        <Z_DOT units="km/s">-2.5303899156444198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:56:00.000Z</EPOCH>
                        <X units="km">2775.8236355673698</X>
                        <Y units="km">3294.0731539205999</Y>
                        <Z units="km">-5262.7641879427601</Z>
                        <X_DOT units="km/s">-6.50594956878163</X_DOT>
                        <Y_DOT units="km/s">3.9040809625576398</Y_DOT>
                        <Z_DOT units="km/s">-0.98470911597160005</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:00:00.000Z</EPOCH>
                        <X units="km">1132.8660470212401</X>
                        <Y units="km">4100.5741358708801</Y>
                        <Z units="km">-5305.3271952794003</Z>
                        <X_DOT units="km/s">-7.1022304264382496</X_DOT>
                        <Y_DOT units="km/s">2.7759122881735099</Y_DOT>
                        <Z_DOT units="km/s">0.63222399916702998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:04:00.000Z</EPOCH>
                        <X units="km">-592.04555566240697</X>
                        <Y units="km">4610.3550980813998</Y>
                        <Z units="km">-4962.9146158706599</Z>
                        <X_DOT units="km/s">-7.1847104750817499</X_DOT>
                        <Y_DOT units="km/s">1.4462793035710799</Y_DOT>
                        <Z_DOT units="km/s">2.2040314110319601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:08:00.000Z</EPOCH>
                        <X units="km">-2274.05844763087</X>
                        <Y units="km">4786.2748671646796</Y>
                        <Z units="km">-4260.1036433188701</Z>
                        <X_DOT units="km/s">-6.7467268177968904</X_DOT>
                        <Y_DOT units="km/s">0.010502890870650001</Y_DOT>
                        <Z_DOT units="km/s">3.6173028267666099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:12:00.000Z</EPOCH>
                        <X units="km">-3791.17205225408</X>
                        <Y units="km">4615.1743003737802</Y>
                        <Z units="km">-3247.5543034162902</Z>
                        <X_DOT units="km/s">-5.8186548695122404</X_DOT>
                        <Y_DOT units="km/s">-1.42801620999753</Y_DOT>
                        <Z_DOT units="km/s">4.7693611520500498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:16:00.000Z</EPOCH>
                        <X units="km">-5032.9964066704597</X>
                        <Y units="km">4108.9793457974502</Y>
                        <Z units="km">-1998.5445871934101</Z>
                        <X_DOT units="km/s">-4.4664450774021498</X_DOT>
                        <Y_DOT units="km/s">-2.7648514339994299</Y_DOT>
                        <Z_DOT units="km/s">5.5755684082297803</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:20:00.000Z</EPOCH>
                        <X units="km">-5908.8763182905705</X>
                        <Y units="km">3304.0478950173101</Y>
                        <Z units="km">-603.82737769605797</Z>
                        <X_DOT units="km/s">-2.7877056719191202</X_DOT>
                        <Y_DOT units="km/s">-3.9021303755846799</Y_DOT>
                        <Z_DOT units="km/s">5.9759526773962</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:24:00.000Z</EPOCH>
                        <X units="km">-6354.7263393370904</X>
                        <Y units="km">2258.6748479145299</Y>
                        <Z units="km">834.94595903576499</Z>
                        <X_DOT units="km/s">-0.90487525513300004</X_DOT>
                        <Y_DOT units="km/s">-4.7561371087644302</Y_DOT>
                        <Z_DOT units="km/s">5.9403443424107101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:28:00.000Z</EPOCH>
                        <X units="km">-6337.9134389246501</X>
                        <Y units="km">1048.86284928447</Y>
                        <Z units="km">2212.7533839418402</Z>
                        <X_DOT units="km/s">1.0440771932606501</X_DOT>
                        <Y_DOT units="km/s">-5.2640021395455596</Y_DOT>
                        <Z_DOT units="km/s">5.4710196536228199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:32:00.000Z</EPOCH>
                        <X units="km">-5859.7237831389402</X>
                        <Y units="km">-237.307615293407</Y>
                        <Z units="km">3429.0258063996498</Z>
                        <X_DOT units="km/s">2.9163042883326802</X_DOT>
                        <Y_DOT units="km/s">-5.3885897298144902</Y_DOT>
                        <Z_DOT units="km/s">4.6025665164472596</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:36:00.000Z</EPOCH>
                        <X units="km">-4955.2070381946796</X>
                        <Y units="km">-1506.2234783620199</Y>
                        <Z units="km">4395.1170696813397</Z>
                        <X_DOT units="km/s">4.5750922045765003</X_DOT>
                        <Y_DOT units="km/s">-5.1211859240267099</Y_DOT>
                        <Z_DOT units="km/s">3.3990715373938198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:40:00.000Z</EPOCH>
                        <X units="km">-3690.4501955783899</X>
                        <Y units="km">-2665.6489146611898</Y>
                        <Z units="km">5040.7960589007598</Z>
                        <X_DOT units="km/s">5.90008199345937</X_DOT>
                        <Y_DOT units="km/s">-4.4818363620964403</Y_DOT>
                        <Z_DOT units="km/s">1.94886080441552</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:44:00.000Z</EPOCH>
                        <X units="km">-2157.59931044431</X>
                        <Y units="km">-3631.4392148547299</Y>
                        <Z units="km">5319.2654476976204</Z>
                        <X_DOT units="km/s">6.79572286898971</X_DOT>
                        <Y_DOT units="km/s">-3.5174404338428098</Y_DOT>
                        <Z_DOT units="km/s">0.35766475932824998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:48:00.000Z</EPOCH>
                        <X units="km">-468.09342177424901</X>
                        <Y units="km">-4333.5718811041597</Y>
                        <Z units="km">5210.4308305908999</Z>
                        <X_DOT units="km/s">7.1976822768595801</X_DOT>
                        <Y_DOT units="km/s">-2.2980464807225802</Y_DOT>
                        <Z_DOT units="km/s">-1.25902906034063</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:52:00.000Z</EPOCH>
                        <X units="km">1255.38814131613</X>
                        <Y units="km">-4721.1218847874898</Y>
                        <Z units="km">4722.2814448232702</Z>
                        <X_DOT units="km/s">7.0771420979815298</X_DOT>
                        <Y_DOT units="km/s">-0.91180759259642996</Y_DOT>
                        <Z_DOT units="km/s">-2.78406868616988</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:56:00.000Z</EPOCH>
                        <X units="km">2887.7187237963699</X>
                        <Y units="km">-4765.8929132989297</Y>
                        <Z units="km">3890.3007642709399</Z>
                        <X_DOT units="km/s">6.4426545369668498</X_DOT>
                        <Y_DOT units="km/s">0.54108817429737999</Y_DOT>
                        <Z_DOT units="km/s">-4.1068044893130304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:00:00.000Z</EPOCH>
                        <X units="km">4310.3072719573702</X>
                        <Y units="km">-4464.5017248362901</Y>
                        <Z units="km">2774.96528100757</Z>
                        <X_DOT units="km/s">5.3398810346930796</X_DOT>
                        <Y_DOT units="km/s">1.95528174416038</Y_DOT>
                        <Z_DOT units="km/s">-5.1308817310921402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:04:00.000Z</EPOCH>
                        <X units="km">5419.7170559375199</X>
                        <Y units="km">-3838.72106876915</Y>
                        <Z units="km">1457.43979404422</Z>
                        <X_DOT units="km/s">3.84876989717527</X_DOT>
                        <Y_DOT units="km/s">3.2277773883240699</Y_DOT>
                        <Z_DOT units="km/s">-5.7813504132236897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:08:00.000Z</EPOCH>
                        <X units="km">6135.2917346803697</X>
                        <Y units="km">-2933.9821284438699</Y>
                        <Z units="km">33.703532795094198</Z>
                        <X_DOT units="km/s">2.0780469380332698</X_DOT>
                        <Y_DOT units="km/s">4.2656817214973897</Y_DOT>
                        <Z_DOT units="km/s">-6.0105305876853103</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:12:00.000Z</EPOCH>
                        <X units="km">6405.1421891234304</X>
                        <Y units="km">-1816.0791903087299</Y>
                        <Z units="km">-1392.49646799385</Z>
                        <X_DOT units="km/s">0.15721437676750999</X_DOT>
                        <Y_DOT units="km/s">4.9932959946848197</Y_DOT>
                        <Z_DOT units="km/s">-5.80182533072428</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:16:00.000Z</EPOCH>
                        <X units="km">6209.9715952096503</X>
                        <Y units="km">-566.31021688030899</Y>
                        <Z units="km">-2717.32702864979</Z>
                        <X_DOT units="km/s">-1.77340432446606</X_DOT>
                        <Y_DOT units="km/s">5.3579397973395997</Y_DOT>
                        <Z_DOT units="km/s">-5.1710911178770598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:20:00.000Z</EPOCH>
                        <X units="km">5564.3856692138197</X>
                        <Y units="km">724.55261388849499</Y>
                        <Z units="km">-3844.52803376167</Z>
                        <X_DOT units="km/s">-3.5734036635250201</X_DOT>
                        <Y_DOT units="km/s">5.3337958179581397</Y_DOT>
                        <Z_DOT units="km/s">-4.1651136644921198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:24:00.000Z</EPOCH>
                        <X units="km">4515.64308298183</X>
                        <Y units="km">1962.9394276767</Y>
                        <Z units="km">-4692.4112735205299</Z>
                        <X_DOT units="km/s">-5.1127483147618804</X_DOT>
                        <Y_DOT units="km/s">4.9234273217250903</Y_DOT>
                        <Z_DOT units="km/s">-2.85771524643551</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:28:00.000Z</EPOCH>
                        <X units="km">3140.0286157437499</X>
                        <Y units="km">3059.2531989273998</Y>
                        <Z units="km">-5199.6813332317797</Z>
                        <X_DOT units="km/s">-6.28097204666871</X_DOT>
                        <Y_DOT units="km/s">4.1570945010829297</Y_DOT>
                        <Z_DOT units="km/s">-1.34391638976572</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:32:00.000Z</EPOCH>
                        <X units="km">1537.23935926938</X>
                        <Y units="km">3934.24217566369</Y>
                        <Z units="km">-5329.7017436783999</Z>
                        <X_DOT units="km/s">-6.9944979810226302</X_DOT>
                        <Y_DOT units="km/s">3.0901910717539902</Y_DOT>
                        <Z_DOT units="km/s">0.26702514164778002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:36:00.000Z</EPOCH>
                        <X units="km">-176.758082611048</X>
                        <Y units="km">4524.5789257596098</Y>
                        <Z units="km">-5073.0156672561798</Z>
                        <X_DOT units="km/s">-7.2020631752591804</X_DOT>
                        <Y_DOT units="km/s">1.79925051407568</Y_DOT>
                        <Z_DOT units="km/s">1.8591715082982401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:40:00.000Z</EPOCH>
                        <X units="km">-1877.92953063139</X>
                        <Y units="km">4787.3339922587802</Y>
                        <Z units="km">-4448.0114700294298</Z>
                        <X_DOT units="km/s">-6.8881054982830996</X_DOT>
                        <Y_DOT units="km/s">0.37678506237241999</Y_DOT>
                        <Z_DOT units="km/s">3.3177179911805901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:44:00.000Z</EPOCH>
                        <X units="km">-3442.9531135349898</X>
                        <Y units="km">4703.0934856100403</Y>
                        <Z units="km">-3499.7074775893102</Z>
                        <X_DOT units="km/s">-6.0741632340371403</X_DOT>
                        <Y_DOT units="km/s">-1.07486606579609</Y_DOT>
                        <Z_DOT units="km/s">4.5368667376008602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:48:00.000Z</EPOCH>
                        <X units="km">-4758.0500261566704</X>
                        <Y units="km">4277.4868879597198</Y>
                        <Z units="km">-2296.6702132380901</Z>
                        <X_DOT units="km/s">-4.8178535580955701</X_DOT>
                        <Y_DOT units="km/s">-2.4505628648000601</Y_DOT>
                        <Z_DOT units="km/s">5.4273588514160398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:52:00.000Z</EPOCH>
                        <X units="km">-5727.2882433700497</X>
                        <Y units="km">3540.97115565082</Y>
                        <Z units="km">-926.22862819019304</Z>
                        <X_DOT units="km/s">-3.2095130384899302</X_DOT>
                        <Y_DOT units="km/s">-3.6498209551670899</Y_DOT>
                        <Z_DOT units="km/s">5.9231495840281303</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:56:00.000Z</EPOCH>
                        <X units="km">-6279.7671864418198</X>
                        <Y units="km">2546.7986142996801</Y>
                        <Z units="km">511.79495792491599</Z>
                        <X_DOT units="km/s">-1.3661704133216199</X_DOT>
                        <Y_DOT units="km/s">-4.5844068929788602</Y_DOT>
                        <Z_DOT units="km/s">5.9869412256635002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:00:00.000Z</EPOCH>
                        <X units="km">-6375.0344720363601</X>
                        <Y units="km">1367.20780131785</Y>
                        <Z units="km">1912.4436527945099</Z>
                        <X_DOT units="km/s">0.57711845676298001</X_DOT>
                        <Y_DOT units="km/s">-5.1854291027866504</Y_DOT>
                        <Z_DOT units="km/s">5.6135859329081201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:04:00.000Z</EPOCH>
                        <X units="km">-6006.1650745835796</X>
                        <Y units="km">88.077689305936104</Y>
                        <Z units="km">3173.4608008007799</Z>
                        <X_DOT units="km/s">2.4778413664950198</X_DOT>
                        <Y_DOT units="km/s">-5.40883504956017</Y_DOT>
                        <Z_DOT units="km/s">4.83056213411834</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:08:00.000Z</EPOCH>
                        <X units="km">-5200.2297851559597</X>
                        <Y units="km">-1197.46880575572</Y>
                        <Z units="km">4202.8972283714502</Z>
                        <X_DOT units="km/s">4.19704802315895</X_DOT>
                        <Y_DOT units="km/s">-5.2386595518853101</Y_DOT>
                        <Z_DOT units="km/s">3.6956915891530899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:12:00.000Z</EPOCH>
                        <X units="km">-4016.1588068228102</X>
                        <Y units="km">-2395.95467138808</Y>
                        <Z units="km">4925.8659605512503</Z>
                        <X_DOT units="km/s">5.6098177696192497</X_DOT>
                        <Y_DOT units="km/s">-4.6878568549544903</Y_DOT>
                        <Z_DOT units="km/s">2.2923727181854399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:16:00.000Z</EPOCH>
                        <X units="km">-2540.2751960301898</X>
                        <Y units="km">-3420.3648929226101</Y>
                        <Z units="km">5289.9273801296704</Z>
                        <X_DOT units="km/s">6.6141178604896096</X_DOT>
                        <Y_DOT units="km/s">-3.7969332392608002</Y_DOT>
                        <Z_DOT units="km/s">0.72308263648003002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:20:00.000Z</EPOCH>
                        <X units="km">-879.92714844877401</X>
                        <Y units="km">-4196.4092122436796</Y>
                        <Z units="km">5268.7804872801798</Z>
                        <X_DOT units="km/s">7.13776934011055</X_DOT>
                        <Y_DOT units="km/s">-2.6307453556255198</Y_DOT>
                        <Z_DOT units="km/s">-0.89816157238106997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:24:00.000Z</EPOCH>
                        <X units="km">844.29648595159995</X>
                        <Y units="km">-4667.81635980786</Y>
                        <Z units="km">4864.0608353524703</Z>
                        <X_DOT units="km/s">7.1431976258471401</X_DOT>
                        <Y_DOT units="km/s">-1.2736868572364299</Y_DOT>
                        <Z_DOT units="km/s">-2.4539174287451302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:28:00.000Z</EPOCH>
                        <X units="km">2507.2134652304599</X>
                        <Y units="km">-4800.3367160530497</Y>
                        <Z units="km">4105.2013220704803</Z>
                        <X_DOT units="km/s">6.62995023478266</X_DOT>
                        <Y_DOT units="km/s">0.17616626895592</Y_DOT>
                        <Z_DOT units="km/s">-3.83133638308778</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:32:00.000Z</EPOCH>
                        <X units="km">3988.03500739934</X>
                        <Y units="km">-4584.2380375238599</Y>
                        <Z units="km">3047.3593323093901</Z>
                        <X_DOT units="km/s">5.6349240084658501</X_DOT>
                        <Y_DOT units="km/s">1.6137659669877</Y_DOT>
                        <Z_DOT units="km/s">-4.9301761999410596</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:36:00.000Z</EPOCH>
                        <X units="km">5179.11801536657</X>
                        <Y units="km">-4035.0958466633101</Y>
                        <Z units="km">1767.49870119207</Z>
                        <X_DOT units="km/s">4.2301798061230098</X_DOT>
                        <Y_DOT units="km/s">2.9345523855617901</Y_DOT>
                        <Z_DOT units="km/s">-5.6701176761682701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:40:00.000Z</EPOCH>
                        <X units="km">5993.8666309764103</X>
                        <Y units="km">-3192.7491359344599</Y>
                        <Z units="km">358.83495428261602</Z>
                        <X_DOT units="km/s">2.5180213511426199</X_DOT>
                        <Y_DOT units="km/s">4.0421595517438202</Y_DOT>
                        <Z_DOT units="km/s">-5.9969326197195603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:44:00.000Z</EPOCH>
                        <X units="km">6373.1511754569001</X>
                        <Y units="km">-2118.43701573625</Y>
                        <Z units="km">-1075.9860454813499</Z>
                        <X_DOT units="km/s">0.62359822776988005</X_DOT>
                        <Y_DOT units="km/s">4.8557769383376703</Y_DOT>
                        <Z_DOT units="km/s">-5.8868039427165897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:48:00.000Z</EPOCH>
                        <X units="km">6289.6829851802404</X>
                        <Y units="km">-890.29119684574903</Y>
                        <Z units="km">-2432.4749651229499</Z>
                        <X_DOT units="km/s">-1.3146181624862601</X_DOT>
                        <Y_DOT units="km/s">5.3163418594387597</Y_DOT>
                        <Z_DOT units="km/s">-5.3482882521006996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:52:00.000Z</EPOCH>
                        <X units="km">5749.9432328131297</X>
                        <Y units="km">402.45697294275402</Y>
                        <Z units="km">-3612.0253995091002</Z>
                        <X_DOT units="km/s">-3.1554968898324498</X_DOT>
                        <Y_DOT units="km/s">5.3909813503299597</Y_DOT>
                        <Z_DOT units="km/s">-4.4214761463425498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:56:00.000Z</EPOCH>
                        <X units="km">4793.5326927113701</X>
                        <Y units="km">1666.06130438081</Y>
                        <Z units="km">-4529.1107061407602</Z>
                        <X_DOT units="km/s">-4.7658600149131702</X_DOT>
                        <Y_DOT units="km/s">5.0750870292860899</Y_DOT>
                        <Z_DOT units="km/s">-3.1745175166577302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:00:00.000Z</EPOCH>
                        <X units="km">3490.0988141601201</X>
                        <Y units="km">2809.06939816356</Y>
                        <Z units="km">-5117.4052451839998</Z>
                        <X_DOT units="km/s">-6.0299722550341901</X_DOT>
                        <Y_DOT units="km/s">4.3921969341196201</Y_DOT>
                        <Z_DOT units="km/s">-1.6982306999117001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:04:00.000Z</EPOCH>
                        <X units="km">1934.1627959611601</X>
                        <Y units="km">3748.8575989103401</Y>
                        <Z units="km">-5334.42514294176</Z>
                        <X_DOT units="km/s">-6.8574176682482202</X_DOT>
                        <Y_DOT units="km/s">3.3918282976222902</Y_DOT>
                        <Z_DOT units="km/s">-0.099273031096639999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:08:00.000Z</EPOCH>
                        <X units="km">238.31225093810599</X>
                        <Y units="km">4417.4459205830299</Y>
                        <Z units="km">-5164.4464137659697</Z>
                        <X_DOT units="km/s">-7.1888623109895002</X_DOT>
                        <Y_DOT units="km/s">2.1457832526629002</Y_DOT>
                        <Z_DOT units="km/s">1.50728335040482</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:12:00.000Z</EPOCH>
                        <X units="km">-1474.76503341699</X>
                        <Y units="km">4766.2874161050504</Y>
                        <Z units="km">-4619.5994833511204</Z>
                        <X_DOT units="km/s">-6.9999652192389501</X_DOT>
                        <Y_DOT units="km/s">0.74329876991490995</Y_DOT>
                        <Z_DOT units="km/s">3.0057021663879002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:16:00.000Z</EPOCH>
                        <X units="km">-3080.9475758885701</X>
                        <Y units="km">4769.7631183477397</Y>
                        <Z units="km">-3739.0826926303498</Z>
                        <X_DOT units="km/s">-6.3032561124900504</X_DOT>
                        <Y_DOT units="km/s">-0.71485445018256</Y_DOT>
                        <Z_DOT units="km/s">4.2874510523264497</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:20:00.000Z</EPOCH>
                        <X units="km">-4463.5432953933596</X>
                        <Y units="km">4427.1488986285904</Y>
                        <Z units="km">-2586.5092674576099</Z>
                        <X_DOT units="km/s">-5.1478717509375098</X_DOT>
                        <Y_DOT units="km/s">-2.1232078798167802</Y_DOT>
                        <Z_DOT units="km/s">5.2588578387853104</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:24:00.000Z</EPOCH>
                        <X units="km">-5521.7834832477802</X>
                        <Y units="km">3762.84713566549</Y>
                        <Z units="km">-1245.47263544677</Z>
                        <X_DOT units="km/s">-3.6166545222645898</X_DOT>
                        <Y_DOT units="km/s">-3.3791136409834901</Y_DOT>
                        <Z_DOT units="km/s">5.8481711184862704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:28:00.000Z</EPOCH>
                        <X units="km">-6178.2995177328103</X>
                        <Y units="km">2824.7950582111398</Y>
                        <Z units="km">186.42748432913899</Z>
                        <X_DOT units="km/s">-1.82065618390023</X_DOT>
                        <Y_DOT units="km/s">-4.3903497832225904</Y_DOT>
                        <Z_DOT units="km/s">6.0112243834382797</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:32:00.000Z</EPOCH>
                        <X units="km">-6385.0036457241704</X>
                        <Y units="km">1681.0838163066001</Y>
                        <Z units="km">1604.71287052243</Z>
                        <X_DOT units="km/s">0.10868941716685999</X_DOT>
                        <Y_DOT units="km/s">-5.0823296496966597</Y_DOT>
                        <Z_DOT units="km/s">5.7353554776530302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:36:00.000Z</EPOCH>
                        <X units="km">-6126.7878881045199</X>
                        <Y units="km">414.96035218477999</Y>
                        <Z units="km">2905.8181311214598</Z>
                        <X_DOT units="km/s">2.02983138643856</X_DOT>
                        <Y_DOT units="km/s">-5.4041911192505401</Y_DOT>
                        <Z_DOT units="km/s">5.0407788146406602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:40:00.000Z</EPOCH>
                        <X units="km">-5422.6219255717697</X>
                        <Y units="km">-881.374530773537</Y>
                        <Z units="km">3994.8216347733901</Z>
                        <X_DOT units="km/s">3.8021494911688198</X_DOT>
                        <Y_DOT units="km/s">-5.3326213949998396</Y_DOT>
                        <Z_DOT units="km/s">3.9787964752490299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:44:00.000Z</EPOCH>
                        <X units="km">-4324.0412319212001</X>
                        <Y units="km">-2113.6105171131098</Y>
                        <Z units="km">4792.4473700170101</Z>
                        <X_DOT units="km/s">5.2966084329883403</X_DOT>
                        <Y_DOT units="km/s">-4.8734060185159001</Y_DOT>
                        <Z_DOT units="km/s">2.62759278111775</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:48:00.000Z</EPOCH>
                        <X units="km">-2911.1996741814501</X>
                        <Y units="km">-3192.2465349598001</Y>
                        <Z units="km">5240.7978862440996</Z>
                        <X_DOT units="km/s">6.4051470927802496</X_DOT>
                        <Y_DOT units="km/s">-4.0605025536698696</Y_DOT>
                        <Z_DOT units="km/s">1.08598093741229</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:52:00.000Z</EPOCH>
                        <X units="km">-1286.91413488901</X>
                        <Y units="km">-4039.0397362241201</Y>
                        <Z units="km">5307.4396985271596</Z>
                        <X_DOT units="km/s">7.0480174604830603</X_DOT>
                        <Y_DOT units="km/s">-2.9531552251780302</Y_DOT>
                        <Z_DOT units="km/s">-0.53393115987829998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:56:00.000Z</EPOCH>
                        <X units="km">430.80442619633402</X>
                        <Y units="km">-4592.58355929766</Y>
                        <Z units="km">4987.6526430608001</Z>
                        <X_DOT units="km/s">7.1790709663635397</X_DOT>
                        <Y_DOT units="km/s">-1.6316005526467701</Y_DOT>
                        <Z_DOT units="km/s">-2.1146739740324998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:00:00.000Z</EPOCH>
                        <X units="km">2117.23963284212</X>
                        <Y units="km">-4812.6898316911402</Y>
                        <Z units="km">4304.7218760340502</Z>
                        <X_DOT units="km/s">6.7888732681285804</X_DOT>
                        <Y_DOT units="km/s">-0.19136559189626001</Y_DOT>
                        <Z_DOT units="km/s">-3.5417009508500201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:04:00.000Z</EPOCH>
                        <X units="km">3649.9059652885298</X>
                        <Y units="km">-4683.28474809202</Y>
                        <Z units="km">3308.2845715544699</Z>
                        <X_DOT units="km/s">5.90541582997262</X_DOT>
                        <Y_DOT units="km/s">1.26325469143143</Y_DOT>
                        <Z_DOT units="km/s">-4.7112434783591803</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:08:00.000Z</EPOCH>
                        <X units="km">4917.4055670248199</X>
                        <Y units="km">-4213.6493558410402</Y>
                        <Z units="km">2070.8222900947699</Z>
                        <X_DOT units="km/s">4.5925982444053597</X_DOT>
                        <Y_DOT units="km/s">2.62656141485123</Y_DOT>
                        <Z_DOT units="km/s">-5.5379058975266799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:12:00.000Z</EPOCH>
                        <X units="km">5827.5762871317502</X>
                        <Y units="km">-3437.8303766651602</Y>
                        <Z units="km">682.44628877570699</Z>
                        <X_DOT units="km/s">2.94590917233378</X_DOT>
                        <Y_DOT units="km/s">3.7991455724983099</Y_DOT>
                        <Z_DOT units="km/s">-5.9611120913909899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:16:00.000Z</EPOCH>
                        <X units="km">6314.3162236669295</X>
                        <Y units="km">-2412.2202630636298</Y>
                        <Z units="km">-755.672224205117</Z>
                        <X_DOT units="km/s">1.0856822006278499</X_DOT>
                        <Y_DOT units="km/s">4.6954064904911501</Y_DOT>
                        <Z_DOT units="km/s">-5.9499156669317399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:20:00.000Z</EPOCH>
                        <X units="km">6342.4897183560597</X>
                        <Y units="km">-1211.4232839710701</Y>
                        <Z units="km">-2138.7761078021699</Z>
                        <X_DOT units="km/s">-0.85204241935210001</X_DOT>
                        <Y_DOT units="km/s">5.2501704860200302</Y_DOT>
                        <Z_DOT units="km/s">-5.5055750259903196</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:24:00.000Z</EPOCH>
                        <X units="km">5910.4532841624195</X>
                        <Y units="km">77.281945346497196</Y>
                        <Z units="km">-3366.2734993701301</Z>
                        <X_DOT units="km/s">-2.7259911727288402</X_DOT>
                        <Y_DOT units="km/s">5.42363365168704</Y_DOT>
                        <Z_DOT units="km/s">-4.6612767342565098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:28:00.000Z</EPOCH>
                        <X units="km">5050.0199338456796</X>
                        <Y units="km">1360.4001218679</Y>
                        <Z units="km">-4349.1090065152403</Z>
                        <X_DOT units="km/s">-4.4003868101512396</X_DOT>
                        <Y_DOT units="km/s">5.2040432088084199</Y_DOT>
                        <Z_DOT units="km/s">-3.4792838009784299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:32:00.000Z</EPOCH>
                        <X units="km">3823.93018852861</X>
                        <Y units="km">2545.0365216636101</Y>
                        <Z units="km">-5016.1659986469203</Z>
                        <X_DOT units="km/s">-5.7547869757664696</X_DOT>
                        <Y_DOT units="km/s">4.6080225105198904</Y_DOT>
                        <Z_DOT units="km/s">-2.0458312133522498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:36:00.000Z</EPOCH>
                        <X units="km">2321.1607523501498</X>
                        <Y units="km">3545.5416170990502</Y>
                        <Z units="km">-5319.2627669777603</Z>
                        <X_DOT units="km/s">-6.6922116418819799</X_DOT>
                        <Y_DOT units="km/s">3.6789246192482099</Y_DOT>
                        <Z_DOT units="km/s">-0.46465180661548999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:40:00.000Z</EPOCH>
                        <X units="km">650.48637200343603</X>
                        <Y units="km">4289.5697809572903</Y>
                        <Z units="km">-5236.4824435230403</Z>
                        <X_DOT units="km/s">-7.1455581945265498</X_DOT>
                        <Y_DOT units="km/s">2.4835703925483901</Y_DOT>
                        <Z_DOT units="km/s">1.1504020446207499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:44:00.000Z</EPOCH>
                        <X units="km">-1067.24720459984</X>
                        <Y units="km">4723.1653924634302</Y>
                        <Z units="km">-4773.6731558339998</Z>
                        <X_DOT units="km/s">-7.0818792193613396</X_DOT>
                        <Y_DOT units="km/s">1.1075339210513599</Y_DOT>
                        <Z_DOT units="km/s">2.68309363742532</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:48:00.000Z</EPOCH>
                        <X units="km">-2707.64096576271</X>
                        <Y units="km">4814.6134868589697</Y>
                        <Z units="km">-3964.08983260999</Z>
                        <X_DOT units="km/s">-6.5047565804830398</X_DOT>
                        <Y_DOT units="km/s">-0.35043987995110998</Y_DOT>
                        <Z_DOT units="km/s">4.0225733786657303</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:52:00.000Z</EPOCH>
                        <X units="km">-4151.5946995628601</X>
                        <Y units="km">4556.8230398039595</Y>
                        <Z units="km">-2866.16498355967</Z>
                        <X_DOT units="km/s">-5.4546054384335703</X_DOT>
                        <Y_DOT units="km/s">-1.78507743478027</Y_DOT>
                        <Z_DOT units="km/s">5.0711452221108404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:56:00.000Z</EPOCH>
                        <X units="km">-5293.9366690748302</X>
                        <Y units="km">3968.0214328001298</Y>
                        <Z units="km">-1559.47000116707</Z>
                        <X_DOT units="km/s">-4.0065216273246103</X_DOT>
                        <Y_DOT units="km/s">-3.0919425892787098</Y_DOT>
                        <Z_DOT units="km/s">5.7514904640230702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:00:00.000Z</EPOCH>
                        <X units="km">-6051.2211284380601</X>
                        <Y units="km">3090.6175245301001</Y>
                        <Z units="km">-139.04779049132</Z>
                        <X_DOT units="km/s">-2.2653829156249299</X_DOT>
                        <Y_DOT units="km/s">-4.1752589143967302</Y_DOT>
                        <Z_DOT units="km/s">6.0128907145870203</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:04:00.000Z</EPOCH>
                        <X units="km">-6368.0094609119697</X>
                        <Y units="km">1988.2251838627999</Y>
                        <Z units="km">1291.5167646299201</Z>
                        <X_DOT units="km/s">-0.35829742125371999</X_DOT>
                        <Y_DOT units="km/s">-4.95522499874372</Y_DOT>
                        <Z_DOT units="km/s">5.8353904838117199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:08:00.000Z</EPOCH>
                        <X units="km">-6221.1162000916802</X>
                        <Y units="km">741.04610362446397</Y>
                        <Z units="km">2627.76800204143</Z>
                        <X_DOT units="km/s">1.5748324292444</X_DOT>
                        <Y_DOT units="km/s">-5.3743893477321896</Y_DOT>
                        <Z_DOT units="km/s">5.2318102486387001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:12:00.000Z</EPOCH>
                        <X units="km">-5621.3578599757802</X>
                        <Y units="km">-560.098153467678</Y>
                        <Z units="km">3772.18938084192</Z>
                        <X_DOT units="km/s">3.3924189112655898</X_DOT>
                        <Y_DOT units="km/s">-5.4022336389367398</Y_DOT>
                        <Z_DOT units="km/s">4.2467181037592701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:16:00.000Z</EPOCH>
                        <X units="km">-4612.6515538847498</X>
                        <Y units="km">-1820.5172097950799</Y>
                        <Z units="km">4641.41756240839</Z>
                        <X_DOT units="km/s">4.9619330122405696</X_DOT>
                        <Y_DOT units="km/s">-5.0371840172834901</Y_DOT>
                        <Z_DOT units="km/s">2.9526852926233902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:20:00.000Z</EPOCH>
                        <X units="km">-3268.6465866000799</X>
                        <Y units="km">-2948.61576785644</Y>
                        <Z units="km">5172.3097423967502</Z>
                        <X_DOT units="km/s">6.1696435255135604</X_DOT>
                        <Y_DOT units="km/s">-4.3063845016118503</Y_DOT>
                        <Z_DOT units="km/s">1.4445436427759999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:24:00.000Z</EPOCH>
                        <X units="km">-1687.21042105793</X>
                        <Y units="km">-3862.5397258606099</Y>
                        <Z units="km">5326.4365522637199</Z>
                        <X_DOT units="km/s">6.9286028242849396</X_DOT>
                        <Y_DOT units="km/s">-3.2633023586618699</Y_DOT>
                        <Z_DOT units="km/s">-0.1678871499514</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:28:00.000Z</EPOCH>
                        <X units="km">16.729749713911399</X>
                        <Y units="km">-4496.0222560931197</Y>
                        <Z units="km">5092.7359082658704</Z>
                        <X_DOT units="km/s">7.18435452373377</X_DOT>
                        <Y_DOT units="km/s">-1.9835572159315999</Y_DOT>
                        <Z_DOT units="km/s">-1.7676968976442</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:32:00.000Z</EPOCH>
                        <X units="km">1719.44845876453</X>
                        <Y units="km">-4803.0894208527498</Y>
                        <Z units="km">4488.2538805984595</Z>
                        <X_DOT units="km/s">6.91847792935949</X_DOT>
                        <Y_DOT units="km/s">-0.55969021462366997</Y_DOT>
                        <Z_DOT units="km/s">-3.2389183891911801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:36:00.000Z</EPOCH>
                        <X units="km">3297.2982289869901</X>
                        <Y units="km">-4761.3775869012397</Y>
                        <Z units="km">3556.9351954643198</Z>
                        <X_DOT units="km/s">6.1500606163717899</X_DOT>
                        <Y_DOT units="km/s">0.90526287267167005</Y_DOT>
                        <Z_DOT units="km/s">-4.4746975978542798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:40:00.000Z</EPOCH>
                        <X units="km">4635.6235042360104</X>
                        <Y units="km">-4373.7951191983102</Y>
                        <Z units="km">2366.50874303002</Z>
                        <X_DOT units="km/s">4.9345744465396599</X_DOT>
                        <Y_DOT units="km/s">2.3049637466314299</Y_DOT>
                        <Z_DOT units="km/s">-5.3848960321226</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:44:00.000Z</EPOCH>
                        <X units="km">5637.1214664483696</X>
                        <Y units="km">-3668.4066404763598</Y>
                        <Z units="km">1003.64090950764</Z>
                        <X_DOT units="km/s">3.3603291662717001</X_DOT>
                        <Y_DOT units="km/s">3.5374201058741401</Y_DOT>
                        <Z_DOT units="km/s">-5.90286148568042</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:48:00.000Z</EPOCH>
                        <X units="km">6229.0276561617602</X>
                        <Y units="km">-2696.46369481991</Y>
                        <Z units="km">-432.36592383845402</Z>
                        <X_DOT units="km/s">1.5422689489847701</X_DOT>
                        <Y_DOT units="km/s">4.5126391973909898</Y_DOT>
                        <Z_DOT units="km/s">-5.9906656625190102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:52:00.000Z</EPOCH>
                        <X units="km">6368.5228693705803</X>
                        <Y units="km">-1528.6644235357201</Y>
                        <Z units="km">-1836.8939456667399</Z>
                        <X_DOT units="km/s">-0.38662882367944001</X_DOT>
                        <Y_DOT units="km/s">5.15962238543477</Y_DOT>
                        <Z_DOT units="km/s">-5.6422443384056704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:56:00.000Z</EPOCH>
                        <X units="km">6045.8443040673301</X>
                        <Y units="km">-249.907925700438</Y>
                        <Z units="km">-3107.7554798858</Z>
                        <X_DOT units="km/s">-2.2856441753914298</X_DOT>
                        <Y_DOT units="km/s">5.4317484731339203</Y_DOT>
                        <Z_DOT units="km/s">-4.8837344613022404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:00:00.000Z</EPOCH>
                        <X units="km">5284.8637520707598</X>
                        <Y units="km">1046.9875448682701</Y>
                        <Z units="km">-4152.6949498795602</Z>
                        <X_DOT units="km/s">-4.0169665155340901</X_DOT>
                        <Y_DOT units="km/s">5.3099958301073498</Y_DOT>
                        <Z_DOT units="km/s">-3.7711874070806402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:04:00.000Z</EPOCH>
                        <X units="km">4141.1594130719204</X>
                        <Y units="km">2268.0763552102499</Y>
                        <Z units="km">-4896.0643183636103</Z>
                        <X_DOT units="km/s">-5.4557881100796699</X_DOT>
                        <Y_DOT units="km/s">4.8039910218880904</Y_DOT>
                        <Z_DOT units="km/s">-2.3860134687070702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:08:00.000Z</EPOCH>
                        <X units="km">2697.8036469620702</X>
                        <Y units="km">3325.0612731149199</Y>
                        <Z units="km">-5284.1693632202296</Z>
                        <X_DOT units="km/s">-6.4990813016109001</X_DOT>
                        <Y_DOT units="km/s">3.9507791977554199</Y_DOT>
                        <Z_DOT units="km/s">-0.82858374329325002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:12:00.000Z</EPOCH>
                        <X units="km">1059.3044518583299</X>
                        <Y units="km">4141.5342146069697</Y>
                        <Z units="km">-5288.9664816467903</Z>
                        <X_DOT units="km/s">-7.0721922336348904</X_DOT>
                        <Y_DOT units="km/s">2.81179147284112</Y_DOT>
                        <Z_DOT units="km/s">0.78892763529537002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:16:00.000Z</EPOCH>
                        <X units="km">-655.82664122197104</X>
                        <Y units="km">4658.3464137232804</Y>
                        <Z units="km">-4909.9999232703303</Z>
                        <X_DOT units="km/s">-7.1337375522646802</X_DOT>
                        <Y_DOT units="km/s">1.4686089507912601</Y_DOT>
                        <Z_DOT units="km/s">2.35011731020405</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:20:00.000Z</EPOCH>
                        <X units="km">-2323.4411054687898</X>
                        <Y units="km">4837.8092731525503</Y>
                        <Z units="km">-4174.4631674244802</Z>
                        <X_DOT units="km/s">-6.6784165870127303</X_DOT>
                        <Y_DOT units="km/s">0.01749117911877</Y_DOT>
                        <Z_DOT units="km/s">3.74227427986991</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:24:00.000Z</EPOCH>
                        <X units="km">-3822.5483316285599</X>
                        <Y units="km">4666.4710625138496</Y>
                        <Z units="km">-3135.3873034164399</Z>
                        <X_DOT units="km/s">-5.7378079681212002</X_DOT>
                        <Y_DOT units="km/s">-1.43697500684533</Y_DOT>
                        <Z_DOT units="km/s">4.8640736178036699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:28:00.000Z</EPOCH>
                        <X units="km">-5044.0397682048397</X>
                        <Y units="km">4156.2661713944699</Y>
                        <Z units="km">-1868.0042952740901</Z>
                        <X_DOT units="km/s">-4.3788803211032699</X_DOT>
                        <Y_DOT units="km/s">-2.7891039213007298</Y_DOT>
                        <Z_DOT units="km/s">5.6330138463067501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:32:00.000Z</EPOCH>
                        <X units="km">-5898.7328820123303</X>
                        <Y units="km">3343.8492409914002</Y>
                        <Z units="km">-464.42970265762398</Z>
                        <X_DOT units="km/s">-2.6998019724757598</X_DOT>
                        <Y_DOT units="km/s">-3.9398658005872802</Y_DOT>
                        <Z_DOT units="km/s">5.9918595175350102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:36:00.000Z</EPOCH>
                        <X units="km">-6324.0938565142696</X>
                        <Y units="km">2288.0716773617901</Y>
                        <Z units="km">973.02689884796905</Z>
                        <X_DOT units="km/s">-0.82308986109670002</X_DOT>
                        <Y_DOT units="km/s">-4.80457448102971</Y_DOT>
                        <Z_DOT units="km/s">5.9135313175514197</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:40:00.000Z</EPOCH>
                        <X units="km">-6288.99253740326</X>
                        <Y units="km">1065.69735593373</Y>
                        <Z units="km">2339.4377818129501</Z>
                        <X_DOT units="km/s">1.1137657647103401</X_DOT>
                        <Y_DOT units="km/s">-5.3196067630002997</Y_DOT>
                        <Z_DOT units="km/s">5.4034422303018799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:44:00.000Z</EPOCH>
                        <X units="km">-5796.0483633607</X>
                        <Y units="km">-234.272254390097</Y>
                        <Z units="km">3535.06466156128</Z>
                        <X_DOT units="km/s">2.9688152991008798</X_DOT>
                        <Y_DOT units="km/s">-5.4472700219866699</Y_DOT>
                        <Z_DOT units="km/s">4.4991520180193101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:48:00.000Z</EPOCH>
                        <X units="km">-4881.3904732253304</X>
                        <Y units="km">-1517.21404784316</Y>
                        <Z units="km">4472.7668108984699</Z>
                        <X_DOT units="km/s">4.6065735233944904</X_DOT>
                        <Y_DOT units="km/s">-5.17868426411043</Y_DOT>
                        <Z_DOT units="km/s">3.2673595915478599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:52:00.000Z</EPOCH>
                        <X units="km">-3611.8448559261201</X>
                        <Y units="km">-2689.8780944527498</Y>
                        <Z units="km">5084.3805483681399</Z>
                        <X_DOT units="km/s">5.9082659525602699</X_DOT>
                        <Y_DOT units="km/s">-4.5339786225713699</Y_DOT>
                        <Z_DOT units="km/s">1.79842540783487</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:56:00.000Z</EPOCH>
                        <X units="km">-2079.90351858339</X>
                        <Y units="km">-3667.14888738728</Y>
                        <Z units="km">5325.5851383487598</Z>
                        <X_DOT units="km/s">6.7800048616350299</X_DOT>
                        <Y_DOT units="km/s">-3.5603758765748701</Y_DOT>
                        <Z_DOT units="km/s">0.19946647708592999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:00:00.000Z</EPOCH>
                        <X units="km">-396.94129384371098</X>
                        <Y units="km">-4378.1561352993704</Y>
                        <Z units="km">5179.0067368106502</Z>
                        <X_DOT units="km/s">7.1592017347586703</X_DOT>
                        <Y_DOT units="km/s">-2.3286122309118098</Y_DOT>
                        <Z_DOT units="km/s">-1.4134402804383499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:04:00.000Z</EPOCH>
                        <X units="km">1314.8337904175901</X>
                        <Y units="km">-4771.3236089761504</Y>
                        <Z units="km">4655.3839923370497</Z>
                        <X_DOT units="km/s">7.01865002470484</X_DOT>
                        <Y_DOT units="km/s">-0.92777280949212004</Y_DOT>
                        <Z_DOT units="km/s">-2.9234582357345502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:08:00.000Z</EPOCH>
                        <X units="km">2931.1318599814299</X>
                        <Y units="km">-4818.0535815406602</Y>
                        <Z units="km">3792.7859560174802</Z>
                        <X_DOT units="km/s">6.36835364321949</X_DOT>
                        <Y_DOT units="km/s">0.54081348336017998</Y_DOT>
                        <Z_DOT units="km/s">-4.2209943684787303</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:12:00.000Z</EPOCH>
                        <X units="km">4334.5232914840499</X>
                        <Y units="km">-4514.84122687742</Y>
                        <Z units="km">2653.92752737515</Z>
                        <X_DOT units="km/s">5.2551951224439204</X_DOT>
                        <Y_DOT units="km/s">1.97062670533135</Y_DOT>
                        <Z_DOT units="km/s">-5.2115073498757702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:16:00.000Z</EPOCH>
                        <X units="km">5422.9834702728303</X>
                        <Y units="km">-3883.6104323301001</Y>
                        <Z units="km">1321.69909204345</Z>
                        <X_DOT units="km/s">3.7599632727525201</X_DOT>
                        <Y_DOT units="km/s">3.2575629336784599</Y_DOT>
                        <Z_DOT units="km/s">-5.8224968692013599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:20:00.000Z</EPOCH>
                        <X units="km">6117.4111298133002</X>
                        <Y units="km">-2970.2006581666801</Y>
                        <Z units="km">-106.845271979936</Z>
                        <X_DOT units="km/s">1.99173172151959</X_DOT>
                        <Y_DOT units="km/s">4.3077117982304403</Y_DOT>
                        <Z_DOT units="km/s">-6.0092179213375898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:24:00.000Z</EPOCH>
                        <X units="km">6367.4894529524499</X>
                        <Y units="km">-1841.03737404716</Y>
                        <Z units="km">-1527.6228948877399</Z>
                        <X_DOT units="km/s">0.079781416058810006</X_DOT>
                        <Y_DOT units="km/s">5.0445351303042898</Y_DOT>
                        <Z_DOT units="km/s">-5.7582461836031902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:28:00.000Z</EPOCH>
                        <X units="km">6155.3800041041804</X>
                        <Y units="km">-578.22773299476103</Y>
                        <Z units="km">-2837.2218753795401</Z>
                        <X_DOT units="km/s">-1.8362612280358801</X_DOT>
                        <Y_DOT units="km/s">5.4147253024820499</Y_DOT>
                        <Z_DOT units="km/s">-5.08853844045586</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:32:00.000Z</EPOCH>
                        <X units="km">5496.9263093575901</X>
                        <Y units="km">726.52911852312798</Y>
                        <Z units="km">-3940.5217339328801</Z>
                        <X_DOT units="km/s">-3.6171381260086801</X_DOT>
                        <Y_DOT units="km/s">5.39210744458211</Y_DOT>
                        <Z_DOT units="km/s">-4.0497276815306904</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:36:00.000Z</EPOCH>
                        <X units="km">4440.3023679911603</X>
                        <Y units="km">1978.68069207443</Y>
                        <Z units="km">-4757.5988316544099</Z>
                        <X_DOT units="km/s">-5.1343202700642196</X_DOT>
                        <Y_DOT units="km/s">4.97913659994492</Y_DOT>
                        <Z_DOT units="km/s">-2.7179494249819598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:40:00.000Z</EPOCH>
                        <X units="km">3062.3281456927598</X>
                        <Y units="km">3087.6483360208399</Y>
                        <Z units="km">-5229.3996973663698</Z>
                        <X_DOT units="km/s">-6.2789695072573704</X_DOT>
                        <Y_DOT units="km/s">4.2061954710965201</Y_DOT>
                        <Z_DOT units="km/s">-1.18990489554785</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:44:00.000Z</EPOCH>
                        <X units="km">1462.83414472288</X>
                        <Y units="km">3973.2664016601002</Y>
                        <Z units="km">-5321.8537425895702</Z>
                        <X_DOT units="km/s">-6.9692315028496896</X_DOT>
                        <Y_DOT units="km/s">3.12911802812491</Y_DOT>
                        <Z_DOT units="km/s">0.42418742577465002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:48:00.000Z</EPOCH>
                        <X units="km">-242.48320931876199</X>
                        <Y units="km">4571.4260499997399</Y>
                        <Z units="km">-5028.1963144597403</Z>
                        <X_DOT units="km/s">-7.1554380992420299</X_DOT>
                        <Y_DOT units="km/s">1.82509567003947</Y_DOT>
                        <Z_DOT units="km/s">2.0082549567109198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:52:00.000Z</EPOCH>
                        <X units="km">-1930.2222606310299</X>
                        <Y units="km">4838.6019043976103</Y>
                        <Z units="km">-4369.4611837440498</Z>
                        <X_DOT units="km/s">-6.8234598867823699</X_DOT>
                        <Y_DOT units="km/s">0.38752843447966001</Y_DOT>
                        <Z_DOT units="km/s">3.4480305251036998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:56:00.000Z</EPOCH>
                        <X units="km">-3478.0102341235402</X>
                        <Y units="km">4755.0225983211503</Y>
                        <Z units="km">-3393.0943373816199</Z>
                        <X_DOT units="km/s">-5.9960172542791801</X_DOT>
                        <Y_DOT units="km/s">-1.08015014756909</Y_DOT>
                        <Z_DOT units="km/s">4.6389714642695701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:00:00.000Z</EPOCH>
                        <X units="km">-4773.2751474223696</X>
                        <Y units="km">4326.2478939612902</Y>
                        <Z units="km">-2169.7192489756699</Z>
                        <X_DOT units="km/s">-4.7317319583248301</X_DOT>
                        <Y_DOT units="km/s">-2.4715060373034898</Y_DOT>
                        <Z_DOT units="km/s">5.4936666381559203</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:04:00.000Z</EPOCH>
                        <X units="km">-5721.5126106555999</X>
                        <Y units="km">3582.9775152116099</Y>
                        <Z units="km">-788.18676207304304</Z>
                        <X_DOT units="km/s">-3.1217118509177402</X_DOT>
                        <Y_DOT units="km/s">-3.6848072918902601</Y_DOT>
                        <Z_DOT units="km/s">5.9486860205873597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:08:00.000Z</EPOCH>
                        <X units="km">-6253.3678573383004</X>
                        <Y units="km">2578.9751208508601</Y>
                        <Z units="km">650.85215448877204</Z>
                        <X_DOT units="km/s">-1.2831671874106201</X_DOT>
                        <Y_DOT units="km/s">-4.6308312408368604</Y_DOT>
                        <Z_DOT units="km/s">5.9698168800262801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:12:00.000Z</EPOCH>
                        <X units="km">-6329.9042731590498</X>
                        <Y units="km">1387.20406569343</Y>
                        <Z units="km">2042.36694835253</Z>
                        <X_DOT units="km/s">0.64924484248849001</X_DOT>
                        <Y_DOT units="km/s">-5.2398795552437996</Y_DOT>
                        <Z_DOT units="km/s">5.5550618436421697</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:16:00.000Z</EPOCH>
                        <X units="km">-5945.5694311766902</X>
                        <Y units="km">94.436408293732399</Y>
                        <Z units="km">3284.77145721632</Z>
                        <X_DOT units="km/s">2.5338043112600799</X_DOT>
                        <Y_DOT units="km/s">-5.4673361014583</Y_DOT>
                        <Z_DOT units="km/s">4.7349326267125198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:20:00.000Z</EPOCH>
                        <X units="km">-5128.5653702366799</X>
                        <Y units="km">-1205.2115135307999</Y>
                        <Z units="km">4287.4765117172801</Z>
                        <X_DOT units="km/s">4.2327446492247596</X_DOT>
                        <Y_DOT units="km/s">-5.29695004426768</Y_DOT>
                        <Z_DOT units="km/s">3.5699206494131301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:24:00.000Z</EPOCH>
                        <X units="km">-3938.6413200571701</X>
                        <Y units="km">-2417.2385963950401</Y>
                        <Z units="km">4977.5486062481004</Z>
                        <X_DOT units="km/s">5.6226058756501196</X_DOT>
                        <Y_DOT units="km/s">-4.7417301544222603</Y_DOT>
                        <Z_DOT units="km/s">2.14569068087137</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:28:00.000Z</EPOCH>
                        <X units="km">-2462.5416322395499</X>
                        <Y units="km">-3453.6572370224499</Y>
                        <Z units="km">5304.9548626457199</Z>
                        <X_DOT units="km/s">6.6031333421740896</X_DOT>
                        <Y_DOT units="km/s">-3.8425206143755202</Y_DOT>
                        <Z_DOT units="km/s">0.56615941266087999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:32:00.000Z</EPOCH>
                        <X units="km">-807.61655958325503</X>
                        <Y units="km">-4239.3043167580799</Y>
                        <Z units="km">5246.0505231116003</Z>
                        <X_DOT units="km/s">7.1038324912106301</X_DOT>
                        <Y_DOT units="km/s">-2.6646804073088299</Y_DOT>
                        <Z_DOT units="km/s">-1.05396109806367</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:36:00.000Z</EPOCH>
                        <X units="km">905.93579918254397</X>
                        <Y units="km">-4717.1955298845696</Y>
                        <Z units="km">4805.2178590813701</Z>
                        <X_DOT units="km/s">7.08874883624999</X_DOT>
                        <Y_DOT units="km/s">-1.2934579860550299</Y_DOT>
                        <Z_DOT units="km/s">-2.5972122451242301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:40:00.000Z</EPOCH>
                        <X units="km">2553.7058757059499</X>
                        <Y units="km">-4852.60773015633</Y>
                        <Z units="km">4014.5272951122101</Z>
                        <X_DOT units="km/s">6.5589425642223302</X_DOT>
                        <Y_DOT units="km/s">0.1719816361498</Y_DOT>
                        <Z_DOT units="km/s">-3.9516763733640099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:44:00.000Z</EPOCH>
                        <X units="km">4016.0053006693001</X>
                        <Y units="km">-4635.60299293757</Y>
                        <Z units="km">2931.4555593504901</Z>
                        <X_DOT units="km/s">5.5525186436668097</X_DOT>
                        <Y_DOT units="km/s">1.62545405712786</Y_DOT>
                        <Z_DOT units="km/s">-5.0188004104019299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:48:00.000Z</EPOCH>
                        <X units="km">5186.5361255442103</X>
                        <Y units="km">-4081.8273391231501</Y>
                        <Z units="km">1634.80616655366</Z>
                        <X_DOT units="km/s">4.1423728206321</X_DOT>
                        <Y_DOT units="km/s">2.9612295619206299</Y_DOT>
                        <Z_DOT units="km/s">-5.7205330431539396</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:52:00.000Z</EPOCH>
                        <X units="km">5980.2094274911396</X>
                        <Y units="km">-3231.4691301422799</Y>
                        <Z units="km">219.02744431604199</Z>
                        <X_DOT units="km/s">2.4312898271670602</X_DOT>
                        <Y_DOT units="km/s">4.0818301861812802</Y_DOT>
                        <Z_DOT units="km/s">-6.00544799269211</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:56:00.000Z</EPOCH>
                        <X units="km">6339.4528055302699</X>
                        <Y units="km">-2146.3607825101699</Y>
                        <Z units="km">-1212.7201748486</Z>
                        <X_DOT units="km/s">0.54435783561563</X_DOT>
                        <Y_DOT units="km/s">4.9055236922137402</Y_DOT>
                        <Z_DOT units="km/s">-5.85284811839007</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:00:00.000Z</EPOCH>
                        <X units="km">6238.4591191094796</X>
                        <Y units="km">-905.41914347169802</Y>
                        <Z units="km">-2556.1913485190498</Z>
                        <X_DOT units="km/s">-1.3805299812665499</X_DOT>
                        <Y_DOT units="km/s">5.3725890783850199</Y_DOT>
                        <Z_DOT units="km/s">-5.2744456082725497</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:04:00.000Z</EPOCH>
                        <X units="km">5684.98881454396</X>
                        <Y units="km">401.209678675308</Y>
                        <Z units="km">-3713.7534692561799</Z>
                        <X_DOT units="km/s">-3.2033166826485502</X_DOT>
                        <Y_DOT units="km/s">5.4497115444644297</Y_DOT>
                        <Z_DOT units="km/s">-4.3132165125161999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:08:00.000Z</EPOCH>
                        <X units="km">4719.6259207477196</X>
                        <Y units="km">1678.7885839698099</Y>
                        <Z units="km">-4601.49926926837</Z>
                        <X_DOT units="km/s">-4.7922144650880503</X_DOT>
                        <Y_DOT units="km/s">5.1321154906782303</Y_DOT>
                        <Z_DOT units="km/s">-3.0397749020181202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:12:00.000Z</EPOCH>
                        <X units="km">3412.6341393395801</X>
                        <Y units="km">2834.8666888886801</Y>
                        <Z units="km">-5155.2377247372197</Z>
                        <X_DOT units="km/s">-6.0331113198514501</X_DOT>
                        <Y_DOT units="km/s">4.44342016000875</Y_DOT>
                        <Z_DOT units="km/s">-1.5467458375082701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:16:00.000Z</EPOCH>
                        <X units="km">1858.7589560081799</X>
                        <Y units="km">3785.8699598820599</Y>
                        <Z units="km">-5334.9739023146703</Z>
                        <X_DOT units="km/s">-6.8372190781641802</X_DOT>
                        <Y_DOT units="km/s">3.4334789842939299</Y_DOT>
                        <Z_DOT units="km/s">0.058064262729709999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:20:00.000Z</EPOCH>
                        <X units="km">170.42293942656099</X>
                        <Y units="km">4462.9861350102701</Y>
                        <Z units="km">-5127.6657032420098</Z>
                        <X_DOT units="km/s">-7.1468242695789499</X_DOT>
                        <Y_DOT units="km/s">2.1747499124553098</Y_DOT>
                        <Z_DOT units="km/s">1.65914880588428</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:24:00.000Z</EPOCH>
                        <X units="km">-1530.23184863093</X>
                        <Y units="km">4817.0263899314796</Y>
                        <Z units="km">-4548.1264300203502</Z>
                        <X_DOT units="km/s">-6.9390949261386403</X_DOT>
                        <Y_DOT units="km/s">0.75736910676608005</Y_DOT>
                        <Z_DOT units="km/s">3.14119435179567</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:28:00.000Z</EPOCH>
                        <X units="km">-3119.9618115958201</X>
                        <Y units="km">4821.9659765848301</Y>
                        <Z units="km">-3638.0533570226398</Z>
                        <X_DOT units="km/s">-6.2278332661195304</X_DOT>
                        <Y_DOT units="km/s">-0.71681491630223004</Y_DOT>
                        <Z_DOT units="km/s">4.3967541141734401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:32:00.000Z</EPOCH>
                        <X units="km">-4483.2321758344597</X>
                        <Y units="km">4476.9523189210504</Y>
                        <Z units="km">-2463.2145093245799</Z>
                        <X_DOT units="km/s">-5.0632017053761302</X_DOT>
                        <Y_DOT units="km/s">-2.1411211306679099</Y_DOT>
                        <Z_DOT units="km/s">5.3339378749104398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:36:00.000Z</EPOCH>
                        <X units="km">-5520.6411008683399</X>
                        <Y units="km">3806.5622543408299</Y>
                        <Z units="km">-1108.8609965948899</Z>
                        <X_DOT units="km/s">-3.5287920020477999</X_DOT>
                        <Y_DOT units="km/s">-3.4115986841935499</Y_DOT>
                        <Z_DOT units="km/s">5.8833462654946196</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:40:00.000Z</EPOCH>
                        <X units="km">-6156.3416100038203</X>
                        <Y units="km">2859.2092375613001</Y>
                        <Z units="km">326.388510193527</Z>
                        <X_DOT units="km/s">-1.7361500048345699</X_DOT>
                        <Y_DOT units="km/s">-4.4348844643861103</Y_DOT>
                        <Z_DOT units="km/s">6.00379280335489</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:44:00.000Z</EPOCH>
                        <X units="km">-6343.8005529725697</X>
                        <Y units="km">1703.68634460813</Y>
                        <Z units="km">1737.8037098863899</Z>
                        <X_DOT units="km/s">0.18356751160067999</X_DOT>
                        <Y_DOT units="km/s">-5.1356188504612597</Y_DOT>
                        <Z_DOT units="km/s">5.6858938242544097</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:48:00.000Z</EPOCH>
                        <X units="km">-6069.3316077724403</X>
                        <Y units="km">424.11048780156898</Y>
                        <Z units="km">3022.32921973986</Z>
                        <X_DOT units="km/s">2.0895475139862798</X_DOT>
                        <Y_DOT units="km/s">-5.4623125835284796</Y_DOT>
                        <Z_DOT units="km/s">4.9529324237447199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:52:00.000Z</EPOCH>
                        <X units="km">-5353.1093684007701</X>
                        <Y units="km">-886.33548495965999</Y>
                        <Z units="km">4086.2671273259198</Z>
                        <X_DOT units="km/s">3.84228552651469</X_DOT>
                        <Y_DOT units="km/s">-5.39138073549376</Y_DOT>
                        <Z_DOT units="km/s">3.8590436423521401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:56:00.000Z</EPOCH>
                        <X units="km">-4247.5576481757298</X>
                        <Y units="km">-2132.32651592507</Y>
                        <Z units="km">4852.1825463148998</Z>
                        <X_DOT units="km/s">5.3142129262161699</X_DOT>
                        <Y_DOT units="km/s">-4.9285825333344704</Y_DOT>
                        <Z_DOT units="km/s">2.4847214638567698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:00:00.000Z</EPOCH>
                        <X units="km">-2833.3359852998701</X>
                        <Y units="km">-3223.37348041105</Y>
                        <Z units="km">5264.5052835798497</Z>
                        <X_DOT units="km/s">6.3989852947438104</X_DOT>
                        <Y_DOT units="km/s">-4.1081282536712198</Y_DOT>
                        <Z_DOT units="km/s">0.93046383871547</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:04:00.000Z</EPOCH>
                        <X units="km">-1213.3450679950599</X>
                        <Y units="km">-4080.3445910444698</Y>
                        <Z units="km">5293.4348192628804</Z>
                        <X_DOT units="km/s">7.0186323847959402</X_DOT>
                        <Y_DOT units="km/s">-2.9898360659267702</Y_DOT>
                        <Z_DOT units="km/s">-0.69077513389902001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:08:00.000Z</EPOCH>
                        <X units="km">494.73992855537199</X>
                        <Y units="km">-4641.0996316697101</Y>
                        <Z units="km">4936.9805118026397</Z>
                        <X_DOT units="km/s">7.1286592263620898</X_DOT>
                        <Y_DOT units="km/s">-1.6546333591098601</Y_DOT>
                        <Z_DOT units="km/s">-2.2615358421081102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:12:00.000Z</EPOCH>
                        <X units="km">2166.9010736599498</X>
                        <Y units="km">-4864.91516487638</Y>
                        <Z units="km">4221.0830276426404</Z>
                        <X_DOT units="km/s">6.7210640153938197</X_DOT>
                        <Y_DOT units="km/s">-0.19906188246706999</Y_DOT>
                        <Z_DOT units="km/s">-3.6678743392129198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:16:00.000Z</EPOCH>
                        <X units="km">3681.6924237123399</X>
                        <Y units="km">-4735.45065500289</Y>
                        <Z units="km">3197.7865089567199</Z>
                        <X_DOT units="km/s">5.8251817684893297</X_DOT>
                        <Y_DOT units="km/s">1.27144611897431</Y_DOT>
                        <Z_DOT units="km/s">-4.8075289924199298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:20:00.000Z</EPOCH>
                        <X units="km">4929.0252619911598</X>
                        <Y units="km">-4261.9903790741701</Y>
                        <Z units="km">1941.5296081619999</Z>
                        <X_DOT units="km/s">4.5058131510020996</X_DOT>
                        <Y_DOT units="km/s">2.6500472896370102</Y_DOT>
                        <Z_DOT units="km/s">-5.59727789594535</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:24:00.000Z</EPOCH>
                        <X units="km">5818.2199142093896</X>
                        <Y units="km">-3478.86135213339</Y>
                        <Z units="km">543.79754382672002</Z>
                        <X_DOT units="km/s">2.85897911714232</X_DOT>
                        <Y_DOT units="km/s">3.8362007488112502</Y_DOT>
                        <Z_DOT units="km/s">-5.9792342035981996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:28:00.000Z</EPOCH>
                        <X units="km">6284.72449378283</X>
                        <Y units="km">-2442.99113356411</Y>
                        <Z units="km">-893.56355408263505</Z>
                        <X_DOT units="km/s">1.00502320439778</X_DOT>
                        <Y_DOT units="km/s">4.7433341541584104</Y_DOT>
                        <Z_DOT units="km/s">-5.9255350578824499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:32:00.000Z</EPOCH>
                        <X units="km">6294.8919874842004</X>
                        <Y units="km">-1229.7255518868601</Y>
                        <Z units="km">-2265.87250772279</Z>
                        <X_DOT units="km/s">-0.92051410634427999</X_DOT>
                        <Y_DOT units="km/s">5.3055241705598402</Y_DOT>
                        <Z_DOT units="km/s">-5.4405710123125903</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:36:00.000Z</EPOCH>
                        <X units="km">5848.3907530869201</X>
                        <Y units="km">72.763631741204904</Y>
                        <Z units="km">-3473.3525999967801</Z>
                        <X_DOT units="km/s">-2.77733890906058</X_DOT>
                        <Y_DOT units="km/s">5.4824572332825801</Y_DOT>
                        <Z_DOT units="km/s">-4.5605065891502798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:40:00.000Z</EPOCH>
                        <X units="km">4978.0644951144304</X>
                        <Y units="km">1369.9951379817701</Y>
                        <Z units="km">-4428.4283206464897</Z>
                        <X_DOT units="km/s">-4.4309986115159496</X_DOT>
                        <Y_DOT units="km/s">5.2621196780440798</Y_DOT>
                        <Z_DOT units="km/s">-3.3501373877032399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:44:00.000Z</EPOCH>
                        <X units="km">3747.34224683306</X>
                        <Y units="km">2568.0596137709899</Y>
                        <Z units="km">-5062.0069416596298</Z>
                        <X_DOT units="km/s">-5.7625663978710104</X_DOT>
                        <Y_DOT units="km/s">4.6611715980027304</Y_DOT>
                        <Z_DOT units="km/s">-1.8976848046333199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:48:00.000Z</EPOCH>
                        <X units="km">2245.5054152934799</X>
                        <Y units="km">3580.33998322156</Y>
                        <Z units="km">-5328.3265165195598</Z>
                        <X_DOT units="km/s">-6.6767277744836599</X_DOT>
                        <Y_DOT units="km/s">3.7232980045998598</Y_DOT>
                        <Z_DOT units="km/s">-0.30816453823585999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:52:00.000Z</EPOCH>
                        <X units="km">581.23625930997196</X>
                        <Y units="km">4333.6258148666502</Y>
                        <Z units="km">-5208.1080758189501</Z>
                        <X_DOT units="km/s">-7.1079854583743503</X_DOT>
                        <Y_DOT units="km/s">2.51585350583388</Y_DOT>
                        <Z_DOT units="km/s">1.3040199452257899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:56:00.000Z</EPOCH>
                        <X units="km">-1125.0805126965899</X>
                        <Y units="km">4773.2636715120198</Y>
                        <Z units="km">-4709.8893024912604</Z>
                        <X_DOT units="km/s">-7.0248820824819296</X_DOT>
                        <Y_DOT units="km/s">1.1252830947696899</Y_DOT>
                        <Z_DOT units="km/s">2.8227623151720298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:00:00.000Z</EPOCH>
                        <X units="km">-2749.8589071339302</X>
                        <Y units="km">4867.0774040096103</Y>
                        <Z units="km">-3869.4846343527001</Z>
                        <X_DOT units="km/s">-6.4323984017052096</X_DOT>
                        <Y_DOT units="km/s">-0.34861690866032002</Y_DOT>
                        <Z_DOT units="km/s">4.1381857982003902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:04:00.000Z</EPOCH>
                        <X units="km">-4175.1063477378202</X>
                        <Y units="km">4607.7793227660204</Y>
                        <Z units="km">-2747.5655809944301</Z>
                        <X_DOT units="km/s">-5.3720095442484803</X_DOT>
                        <Y_DOT units="km/s">-1.79939320027737</Y_DOT>
                        <Z_DOT units="km/s">5.1542489723097296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:08:00.000Z</EPOCH>
                        <X units="km">-5296.9805130961404</X>
                        <Y units="km">4013.6968860113302</Y>
                        <Z units="km">-1425.4681801525501</Z>
                        <X_DOT units="km/s">-3.9195735534509999</X_DOT>
                        <Y_DOT units="km/s">-3.1213562673953099</Y_DOT>
                        <Z_DOT units="km/s">5.7959311528047204</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:12:00.000Z</EPOCH>
                        <X units="km">-6033.5008961102403</X>
                        <Y units="km">3127.6372826254501</Y>
                        <Z units="km">0.60927809777319997</Z>
                        <X_DOT units="km/s">-2.1803658203523102</X_DOT>
                        <Y_DOT units="km/s">-4.2175044709021998</Y_DOT>
                        <Z_DOT units="km/s">6.0152616448604297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:16:00.000Z</EPOCH>
                        <X units="km">-6330.7529088124902</X>
                        <Y units="km">2013.88046163185</Y>
                        <Z units="km">1426.63817700607</Z>
                        <X_DOT units="km/s">-0.28152632422669999</X_DOT>
                        <Y_DOT units="km/s">-5.0070933129516302</Y_DOT>
                        <Z_DOT units="km/s">5.7954538730454601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:20:00.000Z</EPOCH>
                        <X units="km">-6167.0033020689498</X>
                        <Y units="km">753.47661756795401</Y>
                        <Z units="km">2748.4908820188898</Z>
                        <X_DOT units="km/s">1.6376548674006799</X_DOT>
                        <Y_DOT units="km/s">-5.4320480368683404</Y_DOT>
                        <Z_DOT units="km/s">5.1525006963859301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:24:00.000Z</EPOCH>
                        <X units="km">-5554.3227778431101</X>
                        <Y units="km">-561.78152738734696</Y>
                        <Z units="km">3869.7104740846198</Z>
                        <X_DOT units="km/s">3.4366070992453399</X_DOT>
                        <Y_DOT units="km/s">-5.4614786675870102</Y_DOT>
                        <Z_DOT units="km/s">4.1338780233795704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:28:00.000Z</EPOCH>
                        <X units="km">-4537.5880779873896</X>
                        <Y units="km">-1836.18160322213</Y>
                        <Z units="km">4708.6412512257502</Z>
                        <X_DOT units="km/s">4.9842301701344498</X_DOT>
                        <Y_DOT units="km/s">-5.0937435975417102</Y_DOT>
                        <Z_DOT units="km/s">2.8146010327267699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:32:00.000Z</EPOCH>
                        <X units="km">-3191.0382023092502</X>
                        <Y units="km">-2977.1247923666601</Y>
                        <Z units="km">5204.3635338017302</Z>
                        <X_DOT units="km/s">6.1684372386858097</X_DOT>
                        <Y_DOT units="km/s">-4.3562200525163597</Y_DOT>
                        <Z_DOT units="km/s">1.2913414557976299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:36:00.000Z</EPOCH>
                        <X units="km">-1612.7131983061299</X>
                        <Y units="km">-3901.8369084813899</Y>
                        <Z units="km">5321.01702291943</Z>
                        <X_DOT units="km/s">6.9040504687188697</X_DOT>
                        <Y_DOT units="km/s">-3.3028214842180201</Y_DOT>
                        <Z_DOT units="km/s">-0.32505709506762998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:40:00.000Z</EPOCH>
                        <X units="km">82.701001871773897</X>
                        <Y units="km">-4543.27242736465</Y>
                        <Z units="km">5050.2639650645797</Z>
                        <X_DOT units="km/s">7.1383089000399202</X_DOT>
                        <Y_DOT units="km/s">-2.00991300705665</Y_DOT>
                        <Z_DOT units="km/s">-1.91741996256355</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:44:00.000Z</EPOCH>
                        <X units="km">1772.11654544505</X>
                        <Y units="km">-4854.8781129761001</Y>
                        <Z units="km">4411.8316335440704</Z>
                        <X_DOT units="km/s">6.8543302343874997</X_DOT>
                        <Y_DOT units="km/s">-0.57090768393642</Y_DOT>
                        <Z_DOT units="km/s">-3.3703999025273799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:48:00.000Z</EPOCH>
                        <X units="km">3332.8450956137399</X>
                        <Y units="km">-4813.9440327208404</Y>
                        <Z units="km">3452.1185216878798</Z>
                        <X_DOT units="km/s">6.0723918192582698</X_DOT>
                        <Y_DOT units="km/s">0.91003080268633996</Y_DOT>
                        <Z_DOT units="km/s">-4.5783839585750501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:52:00.000Z</EPOCH>
                        <X units="km">4651.4629109282996</X>
                        <Y units="km">-4423.3264025586504</Y>
                        <Z units="km">2240.9251832099399</Z>
                        <X_DOT units="km/s">4.84901861464009</X_DOT>
                        <Y_DOT units="km/s">2.3253280933142699</Y_DOT>
                        <Z_DOT units="km/s">-5.45320216909872</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:56:00.000Z</EPOCH>
                        <X units="km">5632.1048757400304</X>
                        <Y units="km">-3711.3206936895599</Y>
                        <Z units="km">866.43949263848594</Z>
                        <X_DOT units="km/s">3.2731607456259599</X_DOT>
                        <Y_DOT units="km/s">3.571856305421</Y_DOT>
                        <Z_DOT units="km/s">-5.9307777895484204</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:00:00.000Z</EPOCH>
                        <X units="km">6203.5408969709397</X>
                        <Y units="km">-2729.6677879142098</Y>
                        <Z units="km">-571.18859178988805</Z>
                        <X_DOT units="km/s">1.45990351180816</X_DOT>
                        <Y_DOT units="km/s">4.5586253557595597</Y_DOT>
                        <Z_DOT units="km/s">-5.9761872988544003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:04:00.000Z</EPOCH>
                        <X units="km">6324.4529275386303</X>
                        <Y units="km">-1549.77239366507</Y>
                        <Z units="km">-1967.23594733965</Z>
                        <X_DOT units="km/s">-0.45817995403049999</X_DOT>
                        <Y_DOT units="km/s">5.21382399724608</Y_DOT>
                        <Z_DOT units="km/s">-5.5864914422620604</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:08:00.000Z</EPOCH>
                        <X units="km">5986.4317569535597</X>
                        <Y units="km">-257.41092668478097</Y>
                        <Z units="km">-3220.14679048786</Z>
                        <X_DOT units="km/s">-2.3411636494541299</X_DOT>
                        <Y_DOT units="km/s">5.4902367102133098</Y_DOT>
                        <Z_DOT units="km/s">-4.7908278973107201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:12:00.000Z</EPOCH>
                        <X units="km">5214.4653896518103</X>
                        <Y units="km">1053.6202977252599</Y>
                        <Z units="km">-4238.9906607108296</Z>
                        <X_DOT units="km/s">-4.0524574134835003</X_DOT>
                        <Y_DOT units="km/s">5.3686062740398803</Y_DOT>
                        <Z_DOT units="km/s">-3.6479608797027998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:16:00.000Z</EPOCH>
                        <X units="km">4064.9060740584</X>
                        <Y units="km">2288.3694853207899</Y>
                        <Z units="km">-4950.0216066820103</Z>
                        <X_DOT units="km/s">-5.4688135024036102</X_DOT>
                        <Y_DOT units="km/s">4.8585236864650501</Y_DOT>
                        <Z_DOT units="km/s">-2.2413800706336402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:20:00.000Z</EPOCH>
                        <X units="km">2621.2214413837701</X>
                        <Y units="km">3357.5498349127802</Y>
                        <Z units="km">-5301.8748785613498</Z>
                        <X_DOT units="km/s">-6.48879123121774</X_DOT>
                        <Y_DOT units="km/s">3.9972460772562699</Y_DOT>
                        <Z_DOT units="km/s">-0.67294303730001004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:24:00.000Z</EPOCH>
                        <X units="km">987.92708103482198</X>
                        <Y units="km">4183.8553120660099</Y>
                        <Z units="km">-5269.1140168232196</Z>
                        <X_DOT units="km/s">-7.0393755805776497</X_DOT>
                        <Y_DOT units="km/s">2.8467484192932702</Y_DOT>
                        <Z_DOT units="km/s">0.94438465285477002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:28:00.000Z</EPOCH>
                        <X units="km">-716.84375903975103</X>
                        <Y units="km">4707.4005122800199</Y>
                        <Z units="km">-4853.9806243612602</Z>
                        <X_DOT units="km/s">-7.0807238930115801</X_DOT>
                        <Y_DOT units="km/s">1.48939526247799</Y_DOT>
                        <Z_DOT units="km/s">2.4942293995097802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:32:00.000Z</EPOCH>
                        <X units="km">-2369.6671287345298</X>
                        <Y units="km">4889.9794574607204</Y>
                        <Z units="km">-4086.27427845085</Z>
                        <X_DOT units="km/s">-6.6088958979070398</X_DOT>
                        <Y_DOT units="km/s">0.02250732300325</Y_DOT>
                        <Z_DOT units="km/s">3.86460268914648</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:36:00.000Z</EPOCH>
                        <X units="km">-3850.58985792364</X>
                        <Y units="km">4717.9012618999504</Y>
                        <Z units="km">-3021.3697626040998</Z>
                        <X_DOT units="km/s">-5.6567002435251696</X_DOT>
                        <Y_DOT units="km/s">-1.4481258621478901</Y_DOT>
                        <Z_DOT units="km/s">4.9556499651530999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:40:00.000Z</EPOCH>
                        <X units="km">-5051.8003003751801</X>
                        <Y units="km">4203.1476686299302</Y>
                        <Z units="km">-1736.40448223219</Z>
                        <X_DOT units="km/s">-4.29200439577283</X_DOT>
                        <Y_DOT units="km/s">-2.8156230503376598</Y_DOT>
                        <Z_DOT units="km/s">5.6870352906427097</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:44:00.000Z</EPOCH>
                        <X units="km">-5885.5800384058402</X>
                        <Y units="km">3382.7073027462602</Y>
                        <Z units="km">-324.80773366506901</Z>
                        <X_DOT units="km/s">-2.6134609112063099</X_DOT>
                        <Y_DOT units="km/s">-3.9797962867422298</Y_DOT>
                        <Z_DOT units="km/s">6.0042606284854996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:48:00.000Z</EPOCH>
                        <X units="km">-6290.9134300597198</X>
                        <Y units="km">2316.02544918691</Y>
                        <Z units="km">1110.4951815008401</Z>
                        <X_DOT units="km/s">-0.74356219411441005</X_DOT>
                        <Y_DOT units="km/s">-4.8549362164012004</Y_DOT>
                        <Z_DOT units="km/s">5.8832697756994898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:52:00.000Z</EPOCH>
                        <X units="km">-6238.14018898432</X>
                        <Y units="km">1080.6878146132201</Y>
                        <Z units="km">2464.70495451531</Z>
                        <X_DOT units="km/s">1.18057117282716</X_DOT>
                        <Y_DOT units="km/s">-5.3765913520817703</Y_DOT>
                        <Z_DOT units="km/s">5.3326530906208696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:56:00.000Z</EPOCH>
                        <X units="km">-5731.2036769555898</X>
                        <Y units="km">-233.33471586664899</Y>
                        <Z units="km">3638.9745466162399</Z>
                        <X_DOT units="km/s">3.0178858132902402</X_DOT>
                        <Y_DOT units="km/s">-5.5066752880312304</Y_DOT>
                        <Z_DOT units="km/s">4.3930714048496702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:00:00.000Z</EPOCH>
                        <X units="km">-4807.2707399299898</X>
                        <Y units="km">-1530.3898478246899</Y>
                        <Z units="km">4547.7417618098698</Z>
                        <X_DOT units="km/s">4.63431982124479</X_DOT>
                        <Y_DOT units="km/s">-5.2361634431923596</Y_DOT>
                        <Z_DOT units="km/s">3.1337961323695498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:04:00.000Z</EPOCH>
                        <X units="km">-3533.8482785248402</X>
                        <Y units="km">-2716.19619879421</Y>
                        <Z units="km">5124.9642868917899</Z>
                        <X_DOT units="km/s">5.9126233806088901</X_DOT>
                        <Y_DOT units="km/s">-4.5853605003710296</Y_DOT>
                        <Z_DOT units="km/s">1.64716152050344</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:08:00.000Z</EPOCH>
                        <X units="km">-2003.71448764671</X>
                        <Y units="km">-3704.6933865154901</Y>
                        <Z units="km">5328.8407866395701</Z>
                        <X_DOT units="km/s">6.7606876166100198</X_DOT>
                        <Y_DOT units="km/s">-3.60198363182832</Y_DOT>
                        <Z_DOT units="km/s">0.041563116893179999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:12:00.000Z</EPOCH>
                        <X units="km">-328.09991249825401</X>
                        <Y units="km">-4424.2053171103198</Y>
                        <Z units="km">5144.7147519353603</Z>
                        <X_DOT units="km/s">7.1176665459952</X_DOT>
                        <Y_DOT units="km/s">-2.3574424915430701</Y_DOT>
                        <Z_DOT units="km/s">-1.5665302944293999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:16:00.000Z</EPOCH>
                        <X units="km">1371.3297172821599</X>
                        <Y units="km">-4822.5379154053098</Y>
                        <Z units="km">4586.0483148111598</Z>
                        <X_DOT units="km/s">6.9579425979413001</X_DOT>
                        <Y_DOT units="km/s">-0.94172323396951996</Y_DOT>
                        <Z_DOT units="km/s">-3.0606193070819798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:20:00.000Z</EPOCH>
                        <X units="km">2971.1900126104401</X>
                        <Y units="km">-4870.71192606155</Y>
                        <Z units="km">3693.4532923243801</Z>
                        <X_DOT units="km/s">6.2929104479606703</X_DOT>
                        <Y_DOT units="km/s">0.54281963171681002</Y_DOT>
                        <Z_DOT units="km/s">-4.33228293447997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:24:00.000Z</EPOCH>
                        <X units="km">4355.2422046317697</X>
                        <Y units="km">-4565.1012561047</Y>
                        <Z units="km">2531.8240306184798</Z>
                        <X_DOT units="km/s">5.1704541909692798</X_DOT>
                        <Y_DOT units="km/s">1.9884802548529199</Y_DOT>
                        <Z_DOT units="km/s">-5.2888115091727501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:28:00.000Z</EPOCH>
                        <X units="km">5422.8582883932404</X>
                        <Y units="km">-3927.8055866762502</Y>
                        <Z units="km">1185.71405502932</Z>
                        <X_DOT units="km/s">3.67206164848543</X_DOT>
                        <Y_DOT units="km/s">3.28993380124545</Y_DOT>
                        <Z_DOT units="km/s">-5.8601589043901097</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:32:00.000Z</EPOCH>
                        <X units="km">6096.4519070974802</X>
                        <Y units="km">-3005.1163578103701</Y>
                        <Z units="km">-246.80501151869399</Z>
                        <X_DOT units="km/s">1.9070838625616899</X_DOT>
                        <Y_DOT units="km/s">4.3521883584350496</Y_DOT>
                        <Z_DOT units="km/s">-6.0044773886559701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:36:00.000Z</EPOCH>
                        <X units="km">6327.2316393438196</X>
                        <Y units="km">-1864.1462455098999</Y>
                        <Z units="km">-1661.36182663198</Z>
                        <X_DOT units="km/s">0.0046023927796799997</X_DOT>
                        <Y_DOT units="km/s">5.0978471356962496</Y_DOT>
                        <Z_DOT units="km/s">-5.7114706782087596</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:40:00.000Z</EPOCH>
                        <X units="km">6098.7764002097401</X>
                        <Y units="km">-587.86261946259003</Y>
                        <Z units="km">-2955.0079357609002</Z>
                        <X_DOT units="km/s">-1.89646762461284</X_DOT>
                        <Y_DOT units="km/s">5.4730174849780697</Y_DOT>
                        <Z_DOT units="km/s">-5.0031964823463504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:44:00.000Z</EPOCH>
                        <X units="km">5428.11609516727</X>
                        <Y units="km">731.06283903622204</Y>
                        <Z units="km">-4033.7986901815202</Z>
                        <X_DOT units="km/s">-3.6580458494954202</X_DOT>
                        <Y_DOT units="km/s">5.4511679474491803</Y_DOT>
                        <Z_DOT units="km/s">-3.9320774165914001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:48:00.000Z</EPOCH>
                        <X units="km">4364.2966562858701</X>
                        <Y units="km">1997.0518088036699</Y>
                        <Z units="km">-4819.5999976622197</Z>
                        <X_DOT units="km/s">-5.1530205955601698</X_DOT>
                        <Y_DOT units="km/s">5.0346921038364298</Y_DOT>
                        <Z_DOT units="km/s">-2.5765589971287</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:52:00.000Z</EPOCH>
                        <X units="km">2984.6409046009298</X>
                        <Y units="km">3118.5283639814802</Y>
                        <Z units="km">-5255.6280914813997</Z>
                        <X_DOT units="km/s">-6.2742157942841503</X_DOT>
                        <Y_DOT units="km/s">4.2542410547463403</Y_DOT>
                        <Z_DOT units="km/s">-1.03498215580177</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:56:00.000Z</EPOCH>
                        <X units="km">1389.07856756725</X>
                        <Y units="km">4014.4137174829102</Y>
                        <Z units="km">-5310.3824474796402</Z>
                        <X_DOT units="km/s">-6.94142128419585</X_DOT>
                        <Y_DOT units="km/s">3.1660937834718301</Y_DOT>
                        <Z_DOT units="km/s">0.58153522060328</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:00:00.000Z</EPOCH>
                        <X units="km">-306.97968640286598</X>
                        <Y units="km">4619.8292816920502</Y>
                        <Z units="km">-4979.8068255999497</Z>
                        <X_DOT units="km/s">-7.1065477405381801</X_DOT>
                        <Y_DOT units="km/s">1.84819951066808</Y_DOT>
                        <Z_DOT units="km/s">2.1566945905957899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:04:00.000Z</EPOCH>
                        <X units="km">-1980.78600360459</X>
                        <Y units="km">4890.6946845603497</Y>
                        <Z units="km">-4287.5988584759398</Z>
                        <X_DOT units="km/s">-6.7569242364602804</X_DOT>
                        <Y_DOT units="km/s">0.39496520987558997</Y_DOT>
                        <Z_DOT units="km/s">3.5768283272291299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:08:00.000Z</EPOCH>
                        <X units="km">-3510.9449576255802</X>
                        <Y units="km">4806.94603879241</Y>
                        <Z units="km">-3283.6375084557699</Z>
                        <X_DOT units="km/s">-5.9165158912054201</X_DOT>
                        <Y_DOT units="km/s">-1.0889965398015899</Y_DOT>
                        <Z_DOT units="km/s">4.73870932770176</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:12:00.000Z</EPOCH>
                        <X units="km">-4786.13009441539</X>
                        <Y units="km">4374.1470908026304</Y>
                        <Z units="km">-2040.5733962683801</Z>
                        <X_DOT units="km/s">-4.6449048689354004</X_DOT>
                        <Y_DOT units="km/s">-2.4959822368550602</Y_DOT>
                        <Z_DOT units="km/s">5.5569724083448602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:16:00.000Z</EPOCH>
                        <X units="km">-5713.2749680373099</X>
                        <Y units="km">3623.3011386615499</Y>
                        <Z units="km">-648.72883192194899</Z>
                        <X_DOT units="km/s">-3.0338524360799202</X_DOT>
                        <Y_DOT units="km/s">-3.7230616159360799</Y_DOT>
                        <Z_DOT units="km/s">5.9707601329172704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:20:00.000Z</EPOCH>
                        <X units="km">-6224.5704996197801</X>
                        <Y units="km">2608.7407821684401</Y>
                        <Z units="km">790.45432583365596</Z>
                        <X_DOT units="km/s">-1.20076201062879</X_DOT>
                        <Y_DOT units="km/s">-4.6800144909627601</Y_DOT>
                        <Z_DOT units="km/s">5.9489211948584</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:24:00.000Z</EPOCH>
                        <X units="km">-6282.6030648047799</X>
                        <Y units="km">1404.2110258693001</Y>
                        <Z units="km">2171.9131095498901</Z>
                        <X_DOT units="km/s">0.72007922228833998</X_DOT>
                        <Y_DOT units="km/s">-5.2963618984158698</Y_DOT>
                        <Z_DOT units="km/s">5.49267157783384</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:28:00.000Z</EPOCH>
                        <X units="km">-5883.1919239974004</X>
                        <Y units="km">97.426124755594401</Y>
                        <Z units="km">3394.79290697448</Z>
                        <X_DOT units="km/s">2.5878237951782799</X_DOT>
                        <Y_DOT units="km/s">-5.5269406028462198</Y_DOT>
                        <Z_DOT units="km/s">4.6356273397511201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:32:00.000Z</EPOCH>
                        <X units="km">-5055.6537587892099</X>
                        <Y units="km">-1216.4634858427301</Y>
                        <Z units="km">4369.9446711891396</Z>
                        <X_DOT units="km/s">4.2659817748308502</X_DOT>
                        <Y_DOT units="km/s">-5.3553011459911701</Y_DOT>
                        <Z_DOT units="km/s">3.44103739348594</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:36:00.000Z</EPOCH>
                        <X units="km">-3860.5019073868398</X>
                        <Y units="km">-2441.9149933404201</Y>
                        <Z units="km">5026.4577227381196</Z>
                        <X_DOT units="km/s">5.6326601579689699</X_DOT>
                        <Y_DOT units="km/s">-4.7945651522413799</Y_DOT>
                        <Z_DOT units="km/s">1.9966275786958101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:40:00.000Z</EPOCH>
                        <X units="km">-2384.8654572977898</X>
                        <Y units="km">-3489.9613836435701</Y>
                        <Z units="km">5316.7465557577198</Z>
                        <X_DOT units="km/s">6.58923801293429</X_DOT>
                        <Y_DOT units="km/s">-3.8859970410478999</Y_DOT>
                        <Z_DOT units="km/s">0.40781389424468001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:44:00.000Z</EPOCH>
                        <X units="km">-736.06308990245805</X>
                        <Y units="km">-4284.5996532548497</Y>
                        <Z units="km">5219.8825538947503</Z>
                        <X_DOT units="km/s">7.0670272201078896</X_DOT>
                        <Y_DOT units="km/s">-2.695678874235</Y_DOT>
                        <Z_DOT units="km/s">-1.2100125814082701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:48:00.000Z</EPOCH>
                        <X units="km">966.16439126212197</X>
                        <Y units="km">-4768.20004765463</Y>
                        <Z units="km">4743.0122067450902</Z>
                        <X_DOT units="km/s">7.0317605306950099</X_DOT>
                        <Y_DOT units="km/s">-1.3097428333382299</Y_DOT>
                        <Z_DOT units="km/s">-2.7396524483635099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:52:00.000Z</EPOCH>
                        <X units="km">2598.2362473387898</X>
                        <Y units="km">-4905.6244761041798</Y>
                        <Z units="km">3920.8166532017699</Z>
                        <X_DOT units="km/s">6.4859133346310802</X_DOT>
                        <Y_DOT units="km/s">0.17160348271501999</Y_DOT>
                        <Z_DOT units="km/s">-4.0701780151584002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:56:00.000Z</EPOCH>
                        <X units="km">4041.6052672181099</X>
                        <Y units="km">-4686.7820758593598</Y>
                        <Z units="km">2813.0635469915801</Z>
                        <X_DOT units="km/s">5.4687650910637897</X_DOT>
                        <Y_DOT units="km/s">1.6410520441777501</Y_DOT>
                        <Z_DOT units="km/s">-5.1047059112206599</Z_DOT>
                    </stateVector>
                </data>
            </segment>
        </body>
    </oem>
</ndm>
