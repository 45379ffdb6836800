/*
 * fmi3PlatformTypes.h -- the platform types of the FMI 3.0 C API, written for the LandingGear
 * FMU runtime from the FMI 3.0 specification (section 2.2.2 "Platform Dependent Definitions").
 */
#ifndef fmi3PlatformTypes_h
#define fmi3PlatformTypes_h

#include <stdbool.h>
#include <stdint.h>

typedef void *fmi3Instance;            /* an FMU instance */
typedef void *fmi3InstanceEnvironment; /* the importer's environment, passed back to its callbacks */
typedef void *fmi3FMUState;            /* a saved FMU state */
typedef uint32_t fmi3ValueReference;   /* handle of a variable, unique across all types */

typedef float fmi3Float32;
typedef double fmi3Float64;
typedef int8_t fmi3Int8;
typedef uint8_t fmi3UInt8;
typedef int16_t fmi3Int16;
typedef uint16_t fmi3UInt16;
typedef int32_t fmi3Int32;
typedef uint32_t fmi3UInt32;
typedef int64_t fmi3Int64;
typedef uint64_t fmi3UInt64;
typedef bool fmi3Boolean;
typedef char fmi3Char;
typedef const fmi3Char *fmi3String;    /* NUL-terminated UTF-8 */
typedef uint8_t fmi3Byte;
typedef const fmi3Byte *fmi3Binary;    /* length given separately */
typedef bool fmi3Clock;

#define fmi3True true
#define fmi3False false
#define fmi3ClockActive true
#define fmi3ClockInactive false

#endif
