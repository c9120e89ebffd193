//! Just enough of the PE/COFF format (Microsoft, "PE Format") to check a cross-compiled
//! Windows binary without loading it: that it is an x86-64 DLL, and the names it exports.

fn u16_at(bytes: &[u8], at: usize) -> Result<u16, String> {
    bytes.get(at..at + 2).map(|b| u16::from_le_bytes([b[0], b[1]])).ok_or_else(|| format!("truncated at byte {at}"))
}

fn u32_at(bytes: &[u8], at: usize) -> Result<u32, String> {
    bytes
        .get(at..at + 4)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .ok_or_else(|| format!("truncated at byte {at}"))
}

const MACHINE_AMD64: u16 = 0x8664;
const CHARACTERISTIC_DLL: u16 = 0x2000;
const MAGIC_PE32_PLUS: u16 = 0x20b;

/// The exported names of an x86-64 DLL; an error if the bytes are anything else.
pub fn dll_exports_x86_64(bytes: &[u8]) -> Result<Vec<String>, String> {
    if bytes.get(0..2) != Some(b"MZ") {
        return Err("not a PE file (no MZ header)".into());
    }
    let pe = u32_at(bytes, 0x3c)? as usize;
    if bytes.get(pe..pe + 4) != Some(b"PE\0\0") {
        return Err("not a PE file (no PE signature)".into());
    }
    let coff = pe + 4;
    let machine = u16_at(bytes, coff)?;
    if machine != MACHINE_AMD64 {
        return Err(format!("machine type {machine:#x}, not x86-64"));
    }
    let sections = u16_at(bytes, coff + 2)? as usize;
    let optional_size = u16_at(bytes, coff + 16)? as usize;
    if u16_at(bytes, coff + 18)? & CHARACTERISTIC_DLL == 0 {
        return Err("an executable, not a DLL".into());
    }
    let optional = coff + 20;
    if u16_at(bytes, optional)? != MAGIC_PE32_PLUS {
        return Err("not a PE32+ (64-bit) image".into());
    }
    if u32_at(bytes, optional + 108)? == 0 {
        return Err("no data directories, so no exports".into());
    }
    let export_rva = u32_at(bytes, optional + 112)?;
    if export_rva == 0 {
        return Err("no export table".into());
    }
    let section_table = optional + optional_size;
    let offset_of = |rva: u32| -> Result<usize, String> {
        for k in 0..sections {
            let header = section_table + 40 * k;
            let virtual_size = u32_at(bytes, header + 8)?;
            let virtual_address = u32_at(bytes, header + 12)?;
            let raw_size = u32_at(bytes, header + 16)?;
            let raw_pointer = u32_at(bytes, header + 20)?;
            if rva >= virtual_address && rva < virtual_address + virtual_size.max(raw_size) {
                return Ok((rva - virtual_address + raw_pointer) as usize);
            }
        }
        Err(format!("address {rva:#x} is in no section"))
    };
    let directory = offset_of(export_rva)?;
    let count = u32_at(bytes, directory + 24)? as usize;
    let names = offset_of(u32_at(bytes, directory + 32)?)?;
    (0..count)
        .map(|k| {
            let start = offset_of(u32_at(bytes, names + 4 * k)?)?;
            let end = bytes[start..].iter().position(|&b| b == 0).ok_or("unterminated export name")? + start;
            String::from_utf8(bytes[start..end].to_vec()).map_err(|_| "export name is not UTF-8".to_string())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_is_not_a_pe_dll() {
        assert!(dll_exports_x86_64(b"\x7fELF").unwrap_err().contains("MZ"));
        let mut bytes = vec![0u8; 0x100];
        bytes[0..2].copy_from_slice(b"MZ");
        bytes[0x3c] = 0x80;
        assert!(dll_exports_x86_64(&bytes).unwrap_err().contains("PE signature"));
        bytes[0x80..0x84].copy_from_slice(b"PE\0\0");
        bytes[0x84..0x86].copy_from_slice(&0x14cu16.to_le_bytes()); // i386
        assert!(dll_exports_x86_64(&bytes).unwrap_err().contains("not x86-64"));
    }
}
