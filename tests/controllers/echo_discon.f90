! A test controller for curvefast's Bladed-style interface, compiled by gfortran without BIND(C):
! exported as discon_, its character arguments declared CHARACTER(*) so that it reads the hidden
! lengths. It appends every swap array to INFILE.log (call number, records 1..90, the LEN() of the
! three strings) and returns the demands of echo_discon.c: collective pitch 0.02 + 0.01 t rad,
! torque 40 * record 20, yaw rate 0.01 rad/s. INFILE may hold one line "fail_at T".
SUBROUTINE DISCON ( avrSWAP, aviFAIL, accINFILE, avcOUTNAME, avcMSG )
   IMPLICIT NONE
   REAL(4),      INTENT(INOUT) :: avrSWAP(*)
   INTEGER(4),   INTENT(INOUT) :: aviFAIL
   CHARACTER(*), INTENT(IN)    :: accINFILE
   CHARACTER(*), INTENT(IN)    :: avcOUTNAME
   CHARACTER(*), INTENT(INOUT) :: avcMSG
   REAL(8), SAVE    :: FailAt = 1.0D30
   INTEGER, SAVE    :: Calls = 0
   CHARACTER(64)    :: Key
   INTEGER          :: R, Ios, N
   REAL(4)          :: T

   N = NINT( avrSWAP(50) )
   T = avrSWAP(2)
   IF ( NINT( avrSWAP(1) ) == 0 ) THEN
      OPEN ( 91, FILE=accINFILE(1:N), STATUS='OLD', IOSTAT=Ios )
      IF ( Ios == 0 ) THEN
         READ ( 91, *, IOSTAT=Ios ) Key, FailAt
         IF ( Ios /= 0 ) FailAt = 1.0D30
         CLOSE ( 91 )
      END IF
   END IF
   Calls = Calls + 1
   IF ( Calls == 1 ) THEN
      OPEN ( 92, FILE=accINFILE(1:N)//'.log', STATUS='REPLACE' )
   ELSE
      OPEN ( 92, FILE=accINFILE(1:N)//'.log', POSITION='APPEND' )
   END IF
   WRITE ( 92, '(I0,90(1X,ES16.9),3(1X,I0))' ) Calls, ( avrSWAP(R), R = 1, 90 ), LEN(accINFILE), LEN(avcOUTNAME), LEN(avcMSG)
   CLOSE ( 92 )
   avrSWAP(35) = 1.0
   avrSWAP(36) = 0.0
   avrSWAP(45) = 0.02 + 0.01 * T
   avrSWAP(47) = 40.0 * avrSWAP(20)
   avrSWAP(48) = 0.01
   avrSWAP(55) = 0.0
   avrSWAP(56) = 0.0
   avrSWAP(65) = 0.0
   IF ( T >= FailAt ) THEN
      aviFAIL = -1
      avcMSG = 'fortran echo controller failing as asked'//CHAR(0)
   END IF
END SUBROUTINE DISCON
