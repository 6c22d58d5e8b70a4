/* Type-checks the library's exported functions against the official FMI 2.0 function
 * types: every assignment below fails to compile (with -Werror) if a Rust signature
 * differs from the standard's. Run: prints the number of functions checked. */
#include <stdio.h>

#include "arm26.h"

/* a pointer of the official type initialised with the exported function */
#define CHECK(T, f)      \
    do {                 \
        T *p = f;        \
        n += p != NULL;  \
    } while (0)

int main(void) {
    size_t n = 0;
    CHECK(fmi2GetTypesPlatformTYPE, fmi2GetTypesPlatform);
    CHECK(fmi2GetVersionTYPE, fmi2GetVersion);
    CHECK(fmi2SetDebugLoggingTYPE, fmi2SetDebugLogging);
    CHECK(fmi2InstantiateTYPE, fmi2Instantiate);
    CHECK(fmi2FreeInstanceTYPE, fmi2FreeInstance);
    CHECK(fmi2SetupExperimentTYPE, fmi2SetupExperiment);
    CHECK(fmi2EnterInitializationModeTYPE, fmi2EnterInitializationMode);
    CHECK(fmi2ExitInitializationModeTYPE, fmi2ExitInitializationMode);
    CHECK(fmi2TerminateTYPE, fmi2Terminate);
    CHECK(fmi2ResetTYPE, fmi2Reset);
    CHECK(fmi2GetRealTYPE, fmi2GetReal);
    CHECK(fmi2GetIntegerTYPE, fmi2GetInteger);
    CHECK(fmi2GetBooleanTYPE, fmi2GetBoolean);
    CHECK(fmi2GetStringTYPE, fmi2GetString);
    CHECK(fmi2SetRealTYPE, fmi2SetReal);
    CHECK(fmi2SetIntegerTYPE, fmi2SetInteger);
    CHECK(fmi2SetBooleanTYPE, fmi2SetBoolean);
    CHECK(fmi2SetStringTYPE, fmi2SetString);
    CHECK(fmi2GetFMUstateTYPE, fmi2GetFMUstate);
    CHECK(fmi2SetFMUstateTYPE, fmi2SetFMUstate);
    CHECK(fmi2FreeFMUstateTYPE, fmi2FreeFMUstate);
    CHECK(fmi2SerializedFMUstateSizeTYPE, fmi2SerializedFMUstateSize);
    CHECK(fmi2SerializeFMUstateTYPE, fmi2SerializeFMUstate);
    CHECK(fmi2DeSerializeFMUstateTYPE, fmi2DeSerializeFMUstate);
    CHECK(fmi2GetDirectionalDerivativeTYPE, fmi2GetDirectionalDerivative);
    CHECK(fmi2SetRealInputDerivativesTYPE, fmi2SetRealInputDerivatives);
    CHECK(fmi2GetRealOutputDerivativesTYPE, fmi2GetRealOutputDerivatives);
    CHECK(fmi2DoStepTYPE, fmi2DoStep);
    CHECK(fmi2CancelStepTYPE, fmi2CancelStep);
    CHECK(fmi2GetStatusTYPE, fmi2GetStatus);
    CHECK(fmi2GetRealStatusTYPE, fmi2GetRealStatus);
    CHECK(fmi2GetIntegerStatusTYPE, fmi2GetIntegerStatus);
    CHECK(fmi2GetBooleanStatusTYPE, fmi2GetBooleanStatus);
    CHECK(fmi2GetStringStatusTYPE, fmi2GetStringStatus);
    printf("%zu functions match the official types; version %s, platform %s\n", n, fmi2GetVersion(),
           fmi2GetTypesPlatform());
    return n == 34 ? 0 : 1;
}
