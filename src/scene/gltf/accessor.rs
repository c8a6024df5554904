//! Reading accessors into f32 / u32 arrays: every component type, normalized integers
//! (glTF 2.0 §3.11 "Animation" table of normalization formulas, also used by attributes),
//! byteStride, sparse substitution — with bounds checks that return errors, never panic.

use gltf::accessor::{DataType, Dimensions};

fn component_size(t: DataType) -> usize {
    match t {
        DataType::I8 | DataType::U8 => 1,
        DataType::I16 | DataType::U16 => 2,
        DataType::U32 | DataType::F32 => 4,
    }
}

fn components(d: Dimensions) -> usize {
    d.multiplicity()
}

/// One component at `bytes`, as f32, normalized when asked (glTF 2.0 §3.6.2.3 formulas:
/// i8 → max(c/127, −1), u8 → c/255, i16 → max(c/32767, −1), u16 → c/65535).
fn component(bytes: &[u8], t: DataType, normalized: bool) -> f32 {
    match t {
        DataType::F32 => f32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]),
        DataType::U32 => u32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]) as f32,
        DataType::I8 => {
            let c = bytes[0] as i8 as f32;
            if normalized {
                (c / 127.0).max(-1.0)
            } else {
                c
            }
        }
        DataType::U8 => {
            let c = bytes[0] as f32;
            if normalized {
                c / 255.0
            } else {
                c
            }
        }
        DataType::I16 => {
            let c = i16::from_le_bytes([bytes[0], bytes[1]]) as f32;
            if normalized {
                (c / 32767.0).max(-1.0)
            } else {
                c
            }
        }
        DataType::U16 => {
            let c = u16::from_le_bytes([bytes[0], bytes[1]]) as f32;
            if normalized {
                c / 65535.0
            } else {
                c
            }
        }
    }
}

fn integer(bytes: &[u8], t: DataType) -> Result<u32, String> {
    Ok(match t {
        DataType::U8 => bytes[0] as u32,
        DataType::U16 => u16::from_le_bytes([bytes[0], bytes[1]]) as u32,
        DataType::U32 => u32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]),
        other => return Err(format!("index component type {other:?} is not an unsigned integer")),
    })
}

/// The bytes of a buffer view range, checked against the buffer's real length.
fn view_bytes<'b>(view: &gltf::buffer::View<'_>, buffers: &'b [Vec<u8>]) -> Result<&'b [u8], String> {
    let buffer = buffers
        .get(view.buffer().index())
        .ok_or_else(|| format!("buffer view {} refers to missing buffer {}", view.index(), view.buffer().index()))?;
    let end = view.offset().checked_add(view.length()).ok_or("buffer view range overflows")?;
    buffer.get(view.offset()..end).ok_or_else(|| {
        format!(
            "buffer view {} (bytes {}..{end}) lies outside buffer {} ({} bytes)",
            view.index(),
            view.offset(),
            view.buffer().index(),
            buffer.len()
        )
    })
}

/// Element `i` of a strided array inside `bytes`, `size` bytes long.
fn element(bytes: &[u8], offset: usize, stride: usize, i: usize, size: usize, what: &str) -> Result<usize, String> {
    let start = i.checked_mul(stride).and_then(|o| o.checked_add(offset)).ok_or("accessor offset overflows")?;
    if start.checked_add(size).is_none_or(|end| end > bytes.len()) {
        return Err(format!("{what} element {i} lies outside its buffer view"));
    }
    Ok(start)
}

/// Reads an accessor as `count × components` f32 values (row-major, element after element).
pub fn read_f32(accessor: &gltf::Accessor<'_>, buffers: &[Vec<u8>]) -> Result<(Vec<f32>, usize), String> {
    let what = format!("accessor {}", accessor.index());
    let n = components(accessor.dimensions());
    if matches!(accessor.dimensions(), Dimensions::Mat2 | Dimensions::Mat3) && component_size(accessor.data_type()) < 4
    {
        return Err(format!("{what}: padded small-component matrices are not supported"));
    }
    let size = component_size(accessor.data_type());
    let count = accessor.count();
    if count > 1 << 28 {
        return Err(format!("{what}: count {count} is implausibly large"));
    }
    let mut out = vec![0.0f32; count * n];
    if let Some(view) = accessor.view() {
        let bytes = view_bytes(&view, buffers)?;
        let stride = view.stride().unwrap_or(n * size);
        for i in 0..count {
            let start = element(bytes, accessor.offset(), stride, i, n * size, &what)?;
            for c in 0..n {
                out[i * n + c] = component(&bytes[start + c * size..], accessor.data_type(), accessor.normalized());
            }
        }
    }
    if let Some(sparse) = accessor.sparse() {
        let indices_bytes = view_bytes(&sparse.indices().view(), buffers)?;
        let values_bytes = view_bytes(&sparse.values().view(), buffers)?;
        let index_type = match sparse.indices().index_type() {
            gltf::accessor::sparse::IndexType::U8 => DataType::U8,
            gltf::accessor::sparse::IndexType::U16 => DataType::U16,
            gltf::accessor::sparse::IndexType::U32 => DataType::U32,
        };
        let index_size = component_size(index_type);
        for k in 0..sparse.count() {
            let at = element(indices_bytes, sparse.indices().offset(), index_size, k, index_size, "sparse index")?;
            let target = integer(&indices_bytes[at..], index_type)? as usize;
            if target >= count {
                return Err(format!("{what}: sparse index {target} is out of range (count {count})"));
            }
            let at = element(values_bytes, sparse.values().offset(), n * size, k, n * size, "sparse value")?;
            for c in 0..n {
                out[target * n + c] =
                    component(&values_bytes[at + c * size..], accessor.data_type(), accessor.normalized());
            }
        }
    }
    Ok((out, n))
}

/// Reads an index accessor (u8/u16/u32, SCALAR).
pub fn read_indices(accessor: &gltf::Accessor<'_>, buffers: &[Vec<u8>]) -> Result<Vec<u32>, String> {
    if accessor.dimensions() != Dimensions::Scalar {
        return Err(format!("index accessor {} is not SCALAR", accessor.index()));
    }
    if accessor.sparse().is_some() {
        // Rare for indices; read through the float path (exact below 2^24).
        let (values, _) = read_f32(accessor, buffers)?;
        return Ok(values.into_iter().map(|v| v as u32).collect());
    }
    let Some(view) = accessor.view() else {
        return Ok(vec![0; accessor.count()]);
    };
    let bytes = view_bytes(&view, buffers)?;
    let size = component_size(accessor.data_type());
    let stride = view.stride().unwrap_or(size);
    (0..accessor.count())
        .map(|i| {
            let at = element(bytes, accessor.offset(), stride, i, size, "index")?;
            integer(&bytes[at..], accessor.data_type())
        })
        .collect()
}
