/* A fake of the subset of the Cubert Cuvis C API (v3.5.3 forms) that the sources.cuvis plugin uses, for
 * tests on machines without the SDK. Names, macros, enum values and struct layouts follow the SDK header
 * (see ../shared/docs/cuvis-c-api.md); behaviour is scripted through fakecuvis_control.h. Like the real
 * header, the basic types are macros and the enumerators are unscoped. */
#ifndef SPECTRAMAP_FAKE_CUVIS_H
#define SPECTRAMAP_FAKE_CUVIS_H
#include <stdint.h>

#define CUVIS_INT int32_t
#define CUVIS_SIZE uint64_t
#define CUVIS_CHAR char
#define CUVIS_FLAGS uint32_t
#define CUVIS_TIMESTAMP uint64_t
#define CUVIS_MAXBUF 256
#define CUVIS_HANDLE CUVIS_INT
#define CUVIS_MESU CUVIS_HANDLE
#define CUVIS_SESSION_FILE CUVIS_HANDLE
#define CUVIS_CALIB CUVIS_HANDLE
#define CUVIS_ACQ_CONT CUVIS_HANDLE
#define CUVIS_PROC_CONT CUVIS_HANDLE
#define CUVIS_MESU_CUBE_KEY "cube"
#define CUVIS_MESU_GPS_KEY "GPS_data"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum cuvis_status_t {
    status_ok = 1, status_error = -1, status_deferred = -10, status_overwritten = -11, status_timeout = -12,
    status_no_measurement = -20, status_not_available = -30, status_not_processed = -41,
    status_not_stored = -42, status_no_view = -43
} CUVIS_STATUS;
typedef enum cuvis_imbuffer_format_t {
    imbuffer_format_uint8 = 1, imbuffer_format_uint16 = 2, imbuffer_format_uint32 = 3, imbuffer_format_float = 4
} CUVIS_IMBUFFER_FORMAT;
typedef enum cuvis_session_item_type_t {
    session_item_type_frames = 0, session_item_type_frames_no_gaps = 1, session_item_type_references = 2
} CUVIS_SESSION_ITEM_TYPE;
typedef enum cuvis_processing_mode_t {
    Cube_Raw = 0, Cube_DarkSubtract = 1, Cube_Reflectance = 2, Cube_SpectralRadiance = 3, Preview = 5
} CUVIS_PROCESSING_MODE;
typedef enum cuvis_reference_type_t {
    Reference_Dark = 0, Reference_White = 1, Reference_WhiteDark = 2, Reference_SpRad = 3, Reference_Distance = 4
} CUVIS_REFERENCE_TYPE;
typedef enum cuvis_operation_mode_t {
    OperationMode_Software = 1, OperationMode_Internal = 2, OperationMode_External = 3, OperationMode_Undefined = 4
} CUVIS_OPERATION_MODE;
typedef enum cuvis_hardware_state_t {
    hardware_state_offline = 0, hardware_state_partially_online = 1, hardware_state_online = 2
} CUVIS_HARDWARE_STATE;

typedef struct cuvis_imbuffer_t {
    uint8_t const* raw;
    uint32_t bytes;
    uint32_t length;
    uint32_t width, height;
    uint16_t channels;
    CUVIS_IMBUFFER_FORMAT format;
    uint32_t const* wavelength;
} CUVIS_IMBUFFER;
typedef struct cuvis_gps_t {
    double longitude, latitude;
    double altitude;
    CUVIS_TIMESTAMP time;
} CUVIS_GPS;
typedef struct cuvis_proc_args_t {
    CUVIS_PROCESSING_MODE processing_mode;
    CUVIS_INT allow_recalib;
} CUVIS_PROC_ARGS;
typedef struct cuvis_mesu_metadata_t {
    CUVIS_CHAR name[CUVIS_MAXBUF], path[CUVIS_MAXBUF], comment[CUVIS_MAXBUF];
    CUVIS_TIMESTAMP capture_time, factory_calibration;
    CUVIS_CHAR product_name[CUVIS_MAXBUF], serial_number[CUVIS_MAXBUF], assembly[CUVIS_MAXBUF];
    double integration_time;
    CUVIS_INT averages;
    double distance; /* mm; -1 if unset */
    CUVIS_CHAR session_info_name[CUVIS_MAXBUF];
    CUVIS_INT session_info_session_no, session_info_sequence_no;
    CUVIS_PROCESSING_MODE processing_mode, processing_mode_at_capture;
    CUVIS_FLAGS measurement_flags;
    CUVIS_SIZE measurement_frame_id;
} CUVIS_MESU_METADATA;

CUVIS_STATUS cuvis_init(CUVIS_CHAR const* i_settings_path, CUVIS_INT i_global_loglevel, CUVIS_CHAR const* i_logfile_name);
CUVIS_STATUS cuvis_version(CUVIS_CHAR* o_pVersion);
const CUVIS_CHAR* cuvis_get_last_error_msg(void);

CUVIS_STATUS cuvis_session_file_load(const CUVIS_CHAR* i_path, CUVIS_SESSION_FILE* o_pSess);
CUVIS_STATUS cuvis_session_file_get_size(CUVIS_SESSION_FILE i_sess, CUVIS_SESSION_ITEM_TYPE i_type, CUVIS_INT* o_pSize);
CUVIS_STATUS cuvis_session_file_get_mesu(CUVIS_SESSION_FILE i_sess, CUVIS_INT i_frameNo, CUVIS_SESSION_ITEM_TYPE i_type, CUVIS_MESU* o_pMesu);
CUVIS_STATUS cuvis_session_file_get_fps(CUVIS_SESSION_FILE i_sess, double* o_pFps);
CUVIS_STATUS cuvis_session_file_free(CUVIS_SESSION_FILE* io_pSess);

CUVIS_STATUS cuvis_measurement_get_data_image(CUVIS_MESU i_mesu, const CUVIS_CHAR* i_key, CUVIS_IMBUFFER* o_pBuf);
CUVIS_STATUS cuvis_measurement_get_data_gps(CUVIS_MESU i_mesu, const CUVIS_CHAR* i_key, CUVIS_GPS* o_pGps);
CUVIS_STATUS cuvis_measurement_get_metadata(CUVIS_MESU i_mesu, CUVIS_MESU_METADATA* o_pMetadata);
CUVIS_STATUS cuvis_measurement_free(CUVIS_MESU* io_pMesu);

CUVIS_STATUS cuvis_calib_create_from_path(const CUVIS_CHAR* i_factoryDir, CUVIS_CALIB* o_pCalib);
CUVIS_STATUS cuvis_calib_free(CUVIS_CALIB* io_pCalib);

CUVIS_STATUS cuvis_acq_cont_create_from_calib(CUVIS_CALIB i_calib, CUVIS_ACQ_CONT* o_pAcqCont);
CUVIS_STATUS cuvis_acq_cont_create_from_session_file(CUVIS_SESSION_FILE i_sess, CUVIS_INT i_simulate, CUVIS_ACQ_CONT* o_pAcqCont);
CUVIS_STATUS cuvis_acq_cont_get_state(CUVIS_ACQ_CONT i_acqCont, CUVIS_HARDWARE_STATE* o_pState);
CUVIS_STATUS cuvis_acq_cont_operation_mode_set(CUVIS_ACQ_CONT i_acqCont, CUVIS_OPERATION_MODE value);
CUVIS_STATUS cuvis_acq_cont_integration_time_set(CUVIS_ACQ_CONT i_acqCont, double value);
CUVIS_STATUS cuvis_acq_cont_fps_set(CUVIS_ACQ_CONT i_acqCont, double value);
CUVIS_STATUS cuvis_acq_cont_continuous_set(CUVIS_ACQ_CONT i_acqCont, CUVIS_INT value);
CUVIS_STATUS cuvis_acq_cont_capture(CUVIS_ACQ_CONT i_acqCont, CUVIS_MESU* o_pMesu, CUVIS_INT timeout_ms);
CUVIS_STATUS cuvis_acq_cont_get_next_measurement(CUVIS_ACQ_CONT i_acqCont, CUVIS_MESU* o_pMesu, CUVIS_INT timeout_ms);
CUVIS_STATUS cuvis_acq_cont_free(CUVIS_ACQ_CONT* io_pAcqCont);

CUVIS_STATUS cuvis_proc_cont_create_from_calib(CUVIS_CALIB i_calib, CUVIS_PROC_CONT* o_pProcCont);
CUVIS_STATUS cuvis_proc_cont_create_from_session_file(CUVIS_SESSION_FILE i_sess, CUVIS_INT i_loadReferences, CUVIS_PROC_CONT* o_pProcCont);
CUVIS_STATUS cuvis_proc_cont_set_reference(CUVIS_PROC_CONT i_procCont, CUVIS_MESU i_mesu, CUVIS_REFERENCE_TYPE i_type);
CUVIS_STATUS cuvis_proc_cont_set_args(CUVIS_PROC_CONT i_procCont, CUVIS_PROC_ARGS i_args);
CUVIS_STATUS cuvis_proc_cont_apply(CUVIS_PROC_CONT i_procCont, CUVIS_MESU io_mesu);
CUVIS_STATUS cuvis_proc_cont_free(CUVIS_PROC_CONT* io_pProcCont);

#ifdef __cplusplus
}
#endif
#endif
