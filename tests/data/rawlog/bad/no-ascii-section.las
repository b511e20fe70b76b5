~VERSION INFORMATION
 VERS.                 2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0
 WRAP.                  NO : ONE LINE PER TIME STEP
~WELL INFORMATION
 STRT.S              0.000 : START TIME
 STOP.S              0.380 : STOP TIME
 STEP.S              0.020 : STEP
 NULL.             -999.25 : NULL VALUE
 COMP.       TEST OPERATOR : COMPANY
 WELL.          good-small : WELL
 FLD.           TEST FIELD : FIELD
 LOC.                PAD 7 : LOCATION
 SRVC.        TEST SERVICE : SERVICE COMPANY
 DATE.          2026-12-01 : LOG DATE
 UWI.           good-small : UNIQUE WELL ID
 LATI.DEG        55.750000 : WELLHEAD LATITUDE
 LONG.DEG        37.620000 : WELLHEAD LONGITUDE
 ELEV.M              150.0 : WELLHEAD ELEVATION
 EKB.M               155.5 : ROTARY TABLE ELEVATION
~PARAMETER INFORMATION
 TOOL.           GI-1AX-42 : TOOL MODEL
 SNUM.                0017 : TOOL SERIAL
 GKX.DEG/H/G        0.0200 : GYRO G-SENSITIVITY X
 GKY.DEG/H/G       -0.0150 : GYRO G-SENSITIVITY Y
 GKZ.DEG/H/G        0.0100 : GYRO G-SENSITIVITY Z
 GSF.PPM             120.0 : GYRO SCALE-FACTOR ERROR
 FOFS.DEG             12.5 : WHIPSTOCK OFFSET
 TIEMD.M             100.0 : TIE-ON MD
 TIETVD.M             99.5 : TIE-ON TVD
 TIEN.M                3.2 : TIE-ON NORTH
 TIEE.M               -1.1 : TIE-ON EAST
 TIEINC.DEG            5.5 : TIE-ON INCLINATION
 TIEAZ.DEG           123.4 : TIE-ON TRUE AZIMUTH
 OPER.              J. DOE : LOGGING ENGINEER
~CURVE INFORMATION
 TIME.S                    : ELAPSED TIME
 DEPT.M                    : CABLE DEPTH
 GYRO.DEG/H                : ANGULAR RATE ALONG GYRO INPUT AXIS
 ACCX.G                    : ACCELEROMETER X
 ACCY.G                    : ACCELEROMETER Y
 ACCZ.G                    : ACCELEROMETER Z
 FRAM.DEG                  : FRAME ANGLE TO HOUSING
 TEMP.DEGC                 : PROBE TEMPERATURE
~OTHER
 A tiny raw log for the tests: 20 rows at 50 Hz, the probe at rest at 50 m.
