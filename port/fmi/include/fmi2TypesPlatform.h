/* FMI 2.0 platform types, written for rtire from the FMI 2.0.3 specification (Modelica
 * Association, "Functional Mock-up Interface for Model Exchange and Co-Simulation", section
 * 2.1.2). The names and types are the standard's; a host compiled against the standard's own
 * headers sees the same ABI. */
#ifndef fmi2TypesPlatform_h
#define fmi2TypesPlatform_h

/** The platform tag returned by fmi2GetTypesPlatform: the standard's default types. */
#define fmi2TypesPlatform "default"

typedef void* fmi2Component;             /**< pointer to an FMU instance */
typedef void* fmi2ComponentEnvironment;  /**< pointer to the host's data, passed back to it */
typedef void* fmi2FMUstate;              /**< pointer to a saved FMU state */
typedef unsigned int fmi2ValueReference; /**< handle of a variable (modelDescription.xml) */
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;                 /**< fmi2True or fmi2False */
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;      /**< NUL-terminated, UTF-8 */
typedef char fmi2Byte;                   /**< one byte of a serialized FMU state */

#define fmi2True 1
#define fmi2False 0

#endif /* fmi2TypesPlatform_h */
