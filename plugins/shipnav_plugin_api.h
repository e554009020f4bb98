/* shipnav third-party bias-strategy plugin API (C, stable ABI).
 *
 * A plugin is a shared library exporting
 *
 *     int shipnav_plugin_api_version(void);                                   -- returns SHIPNAV_PLUGIN_API_VERSION
 *     int shipnav_plugin_register(int api_version, const ShipnavRegistrar*);  -- registers its strategies
 *
 * The host (plugins/plugin_loader.hpp) dlopens it with RTLD_NOW | RTLD_LOCAL, checks the version the plugin
 * was built against, then calls shipnav_plugin_register with its own version and a registrar, through which
 * the plugin adds one or more strategies, each described by a ShipnavStrategyVtable of plain C functions.
 * Nothing crosses the boundary but plain C types: no C++ objects, no exceptions (a plugin must not let one
 * escape), no ownership transfer of memory (the host copies everything it receives before returning).
 *
 * Units and axes: SI (rad/s, m/s^2), body FRD, axis order gyro x, y, z, accel x, y, z (SHIPNAV_AXES = 6).
 * Thread safety: estimate() may be called concurrently on the same instance; it must not modify it.
 * Versioning: any change to a struct or a signature below increments SHIPNAV_PLUGIN_API_VERSION; the host
 * refuses a plugin built for another version, with a message naming both.
 */
#ifndef SHIPNAV_PLUGIN_API_H
#define SHIPNAV_PLUGIN_API_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SHIPNAV_PLUGIN_API_VERSION 1
#define SHIPNAV_AXES 6
#define SHIPNAV_MESSAGE_SIZE 512

/* Return codes of the plugin functions. */
#define SHIPNAV_OK 0
#define SHIPNAV_ERROR 1             /* message filled with the reason */
#define SHIPNAV_ERROR_VERSION 2     /* shipnav_plugin_register: unsupported host API version */

/* The IMU - TG difference on a uniform grid (METHOD.md section 5 notation: x = IMU, y = TG, d = x - y).
 * Arrays of n values each, valid only during the call. */
typedef struct ShipnavDifferenceSeries {
  size_t n;
  double rate_hz;
  const double* t_s;                  /* time since the first grid point [s] */
  const double* imu[SHIPNAV_AXES];    /* x_i */
  const double* tg[SHIPNAV_AXES];     /* y_i */
  const double* diff[SHIPNAV_AXES];   /* d_i */
} ShipnavDifferenceSeries;

/* What estimate() fills. The host zero-initialises it, sets observable[] to 1 and message to "". */
typedef struct ShipnavBiasResult {
  double bias[SHIPNAV_AXES];          /* SI */
  double sigma[SHIPNAV_AXES];         /* 1-sigma, SI; 0 = no uncertainty model */
  int observable[SHIPNAV_AXES];       /* 0 for an axis the strategy cannot observe */
  char message[SHIPNAV_MESSAGE_SIZE]; /* the error (on SHIPNAV_ERROR) or a warning (on SHIPNAV_OK), NUL-terminated */
} ShipnavBiasResult;

/* One init.params entry, as text (the plugin parses and validates it). */
typedef struct ShipnavParam {
  const char* key;
  const char* value;
} ShipnavParam;

/* A strategy. The vtable and its strings must stay valid while the library is loaded (static storage). */
typedef struct ShipnavStrategyVtable {
  size_t struct_size;        /* sizeof(ShipnavStrategyVtable) as the plugin was compiled */
  const char* name;          /* registry name, e.g. "trimmed_mean" */
  const char* description;   /* one line */
  /* Creates an instance from the parameters. Unknown keys must be rejected (return SHIPNAV_ERROR with a
   * message naming them and the known keys). On success *instance is set (may be NULL for stateless ones). */
  int (*create)(const ShipnavParam* params, size_t n_params, void** instance, char* message, size_t message_size);
  /* Frees an instance from create (called once; may be NULL if there is nothing to free). */
  void (*destroy)(void* instance);
  /* Estimates the six biases. Returns SHIPNAV_OK or SHIPNAV_ERROR (reason in result->message). */
  int (*estimate)(const void* instance, const ShipnavDifferenceSeries* series, ShipnavBiasResult* result);
} ShipnavStrategyVtable;

/* Given to shipnav_plugin_register. add_strategy returns SHIPNAV_OK, or SHIPNAV_ERROR with the reason written
 * to message (e.g. the name is already registered); the vtable pointer is kept by the host. */
typedef struct ShipnavRegistrar {
  void* host;
  int (*add_strategy)(void* host, const ShipnavStrategyVtable* vtable, char* message, size_t message_size);
} ShipnavRegistrar;

typedef int (*ShipnavPluginApiVersionFn)(void);
typedef int (*ShipnavPluginRegisterFn)(int api_version, const ShipnavRegistrar* registrar);

#define SHIPNAV_PLUGIN_VERSION_SYMBOL "shipnav_plugin_api_version"
#define SHIPNAV_PLUGIN_REGISTER_SYMBOL "shipnav_plugin_register"

#ifdef __cplusplus
}
#endif

#endif /* SHIPNAV_PLUGIN_API_H */
