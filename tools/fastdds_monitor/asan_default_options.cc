// AddressSanitizer's defaults for this program only (sanitizer builds; nothing otherwise).
//
// Debian's Fast DDS 2.9 deletes its statistics readers through a base-class pointer whose
// size differs from the allocated type's (StatisticsReaderImpl, 64 bytes, freed as an
// RTPSReader of 56: ~RTPSReader, from DomainParticipant::delete_contained_entities), which
// ASan reports as new-delete-type-mismatch and aborts on at every clean exit. That is the
// library's bug, not ours, so the check is off here alone; every other check stays on, and
// every other program keeps all of them. ASAN_OPTIONS still overrides what it names.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif
