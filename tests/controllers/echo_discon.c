/* A test controller for curvefast's Bladed-style interface (C binding, exported as DISCON).
 *
 * It appends every swap array it is handed to INFILE.log (one line per call: the call number,
 * records 1..90, the string lengths it sees and the OUTNAME string) and returns simple demands:
 *   collective pitch (record 45)     0.02 + 0.01 t rad, individual (42..44) 0.01 k + 0.01 t rad,
 *   generator torque (record 47)     TORQUE_GAIN * record 20 (N m),
 *   yaw rate (record 48)             0.01 rad/s,
 *   contactor 1, brake 0 (records 35, 36); no overrides.
 * INFILE holds "key value" lines that make it misbehave from a time on:
 *   fail_at T, warn_at T, stop_at T, pitch_override_at T, torque_override_at T,
 *   rate_actuator_at T, yaw_torque_at T, contactor2_at T, brake_at T, nan_at T, logging_at T.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#define TORQUE_GAIN 40.0f
#define NKEYS 11
static const char *keys[NKEYS] = {"fail_at", "warn_at", "stop_at", "pitch_override_at", "torque_override_at",
                                  "rate_actuator_at", "yaw_torque_at", "contactor2_at", "brake_at", "nan_at", "logging_at"};
static double at[NKEYS];
static long calls = 0;

static void read_config(const char *path) {
    for (int i = 0; i < NKEYS; i++) at[i] = 1e30;
    FILE *f = fopen(path, "r");
    if (!f) return;
    char k[64];
    double v;
    while (fscanf(f, "%63s %lf", k, &v) == 2)
        for (int i = 0; i < NKEYS; i++)
            if (strcmp(k, keys[i]) == 0) at[i] = v;
    fclose(f);
}

void DISCON(float *avrSWAP, int *aviFAIL, const char *accINFILE, const char *avcOUTNAME, char *avcMSG) {
    float t = avrSWAP[1];
    if (avrSWAP[0] == 0.0f) read_config(accINFILE);
    calls++;
    char logname[1100];
    snprintf(logname, sizeof logname, "%s.log", accINFILE);
    FILE *log = fopen(logname, calls == 1 ? "w" : "a");
    if (log) {
        fprintf(log, "%ld", calls);
        for (int r = 1; r <= 90; r++) fprintf(log, " %.9g", avrSWAP[r - 1]);
        fprintf(log, " %zu %zu %s\n", strlen(accINFILE), strlen(avcOUTNAME), avcOUTNAME);
        fclose(log);
    }
    avrSWAP[34] = 1.0f;
    avrSWAP[35] = t >= at[8] ? 1.0f : 0.0f;
    avrSWAP[44] = 0.02f + 0.01f * t;
    for (int k = 1; k <= 3; k++) avrSWAP[40 + k] = 0.01f * k + 0.01f * t;
    avrSWAP[46] = TORQUE_GAIN * avrSWAP[19];
    avrSWAP[47] = 0.01f;
    avrSWAP[54] = t >= at[3] ? 1.0f : 0.0f;
    avrSWAP[55] = t >= at[4] ? 1.0f : 0.0f;
    avrSWAP[64] = t >= at[10] ? 2.0f : 0.0f;
    if (t >= at[5]) avrSWAP[9] = 1.0f;
    if (t >= at[6]) avrSWAP[28] = 1.0f;
    if (t >= at[7]) avrSWAP[34] = 2.0f;
    if (t >= at[9]) avrSWAP[46] = NAN;
    if (t >= at[0]) {
        *aviFAIL = -1;
        snprintf(avcMSG, (size_t)avrSWAP[48], "echo controller failing as asked at t = %.3f", t);
    } else if (t >= at[2]) {
        avrSWAP[0] = -1.0f;
        snprintf(avcMSG, (size_t)avrSWAP[48], "echo controller asks to stop");
    } else if (t >= at[1]) {
        *aviFAIL = 1;
        snprintf(avcMSG, (size_t)avrSWAP[48], "echo controller warning");
    }
}
